// The D3D11 context. The D3D interfaces are only forward-declared, so this header compiles
// without the Windows SDK; the implementation includes d3d11.h.
#pragma once

#include <hbao/HBAO.h>

struct ID3D11Device;
struct ID3D11DeviceContext;
struct ID3D11ShaderResourceView;
struct ID3D11RenderTargetView;

namespace hbao::d3d11 {

struct ContextCreateInfo {
    ID3D11Device* device = nullptr;
    CustomHeap heap;
    Version headerVersion = kHeaderVersion;
};

struct Texture {
    ID3D11ShaderResourceView* shaderResourceView = nullptr;
    TextureInfo info;
};

// A texture is absent (no second layer, no normals) when its view is null.
using InputData = InputDataOf<Texture>;

struct OutputTarget {
    ID3D11RenderTargetView* renderTargetView = nullptr;
    TextureInfo info;
};
using OutputData = OutputDataOf<OutputTarget>;

class Context : public ContextBase {
public:
    using ContextBase::PreCreateTargets;
    virtual Result RenderAO(ID3D11DeviceContext* deviceContext, const InputData& input,
                            const Parameters& parameters, const OutputData& output) = 0;

protected:
    ~Context() override = default;
};

Result CreateContext(const ContextCreateInfo& createInfo, Context** context);

}  // namespace hbao::d3d11

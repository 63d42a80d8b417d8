// The D3D12 context. The D3D interfaces are only forward-declared, so this header compiles
// without the Windows SDK; descriptor handles and resource states are their plain integer values.
#pragma once

#include <hbao/HBAO.h>

#include <cstddef>

struct ID3D12Device;
struct ID3D12GraphicsCommandList;
struct ID3D12Resource;
struct ID3D12DescriptorHeap;

namespace hbao::d3d12 {

// A range of a descriptor heap the application lends the context: baseIndex .. baseIndex+count-1.
struct DescriptorHeapRange {
    ID3D12DescriptorHeap* heap = nullptr;
    uint32_t baseIndex = 0;
    uint32_t count = 0;
};

struct ContextCreateInfo {
    ID3D12Device* device = nullptr;
    uint32_t nodeMask = 1;
    DescriptorHeapRange shaderVisibleCbvSrvUav;  // D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV
    DescriptorHeapRange renderTargetViews;       // D3D12_DESCRIPTOR_HEAP_TYPE_RTV
    // Calls recorded before the GPU finishes the oldest one; sizes the constant-buffer ring (the
    // original overwrote one buffer on every call, which races with frames in flight).
    uint32_t maxCallsInFlight = 8;
    CustomHeap heap;
    Version headerVersion = kHeaderVersion;
};

struct CpuDescriptorHandle {
    size_t ptr = 0;
};

struct Texture {
    ID3D12Resource* resource = nullptr;
    CpuDescriptorHandle shaderResourceView;
    uint32_t state = 0;  // the D3D12_RESOURCE_STATES it is in on entry, and left in on exit
    TextureInfo info;
};

// A texture is absent (no second layer, no normals) when its resource is null.
using InputData = InputDataOf<Texture>;

struct OutputTarget {
    ID3D12Resource* resource = nullptr;
    CpuDescriptorHandle renderTargetView;
    uint32_t state = 0;
    TextureInfo info;
};
using OutputData = OutputDataOf<OutputTarget>;

class Context : public ContextBase {
public:
    using ContextBase::PreCreateTargets;
    virtual Result RenderAO(ID3D12GraphicsCommandList* commandList, const InputData& input,
                            const Parameters& parameters, const OutputData& output) = 0;

protected:
    ~Context() override = default;
};

Result CreateContext(const ContextCreateInfo& createInfo, Context** context);

}  // namespace hbao::d3d12

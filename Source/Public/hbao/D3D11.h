// The D3D11 context. It records into the application's device context (immediate or deferred)
// and restores every piece of pipeline state it touches before RenderAO returns. The D3D
// interfaces are only forward-declared, so this header compiles without the Windows SDK; the
// implementation includes d3d11.h.
#pragma once

#include <hbao/HBAO.h>

struct ID3D11Device;
struct ID3D11DeviceContext;
struct ID3D11ShaderResourceView;
struct ID3D11RenderTargetView;

namespace hbao::d3d11 {

struct ContextCreateInfo {
    // Feature level 11_0 or above (compute shader 5.0).
    ID3D11Device* device = nullptr;
    // Calls recorded before the GPU finishes the oldest one (views per frame times frames in
    // flight); sizes the rings of timestamp queries and coverage read-backs, which are read
    // without waiting.
    uint32_t maxCallsInFlight = 8;
    // Timestamps before the first pass and after each one (GetTimings), from
    // D3D11_QUERY_TIMESTAMP queries inside a D3D11_QUERY_TIMESTAMP_DISJOINT one per call. Only
    // calls on the immediate context are timed, and only they count the coverage report: the
    // context cannot tell when a deferred context's command list has run.
    bool enableTimestamps = false;
    BlurPasses blurPasses = BlurPasses::Auto;
    CustomHeap heap;
    Version headerVersion = kHeaderVersion;
};

// An input texture: a shader resource view of a 2D (or 2D multisampled) texture, of a format the
// shaders read as float (a depth buffer made typeless, viewed as R32_FLOAT,
// R24_UNORM_X8_TYPELESS, ...). Its resource is checked against `info`: one smaller than info
// says, of another sample count or not a 2D texture is refused, naming the field.
struct Texture {
    ID3D11ShaderResourceView* shaderResourceView = nullptr;
    TextureInfo info;
};

// A texture is absent (no second layer, no normals) when its view is null.
using InputData = InputDataOf<Texture>;

// The output, as a render target view of a 2D texture. The compute passes write it (through an
// unordered access view the context makes once per output texture and keeps) when the texture
// has D3D11_BIND_UNORDERED_ACCESS, one sample, a format of R8G8B8A8_UNORM, R16G16B16A16_FLOAT or
// R32G32B32A32_FLOAT (or their typeless formats viewed as those, not sRGB) that the device loads
// from typed UAVs, and the blend mode is not custom; otherwise a full-screen pixel pass draws it
// with the blend state, in every sample. The output must not be bound for reading in any stage:
// D3D11 unbinds a resource from its shader resource slots when it is bound for writing.
struct OutputTarget {
    ID3D11RenderTargetView* renderTargetView = nullptr;
    TextureInfo info;
};
using OutputData = OutputDataOf<OutputTarget>;

class Context : public ContextBase {
public:
    using ContextBase::PreCreateTargets;
    // Runs the passes on `deviceContext`. Every piece of state it sets is restored before it
    // returns: the compute and pixel stages' shaders, constant buffers, shader resources, samplers
    // and (compute) unordered access views; the vertex, hull, domain and geometry shaders; the
    // render targets, depth-stencil view and output-merger UAVs; viewports and scissor rectangles;
    // the blend state, its factor and sample mask; the depth-stencil state and stencil reference;
    // the rasterizer state; the input layout; the primitive topology; predication. A failure runs
    // nothing.
    virtual Result RenderAO(ID3D11DeviceContext* deviceContext, const InputData& input,
                            const Parameters& parameters, const OutputData& output) = 0;

protected:
    ~Context() override = default;
};

Result CreateContext(const ContextCreateInfo& createInfo, Context** context);

}  // namespace hbao::d3d11

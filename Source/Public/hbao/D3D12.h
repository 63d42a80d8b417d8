// The D3D12 context. It records into the application's command list and submits nothing itself.
// The D3D interfaces are only forward-declared, so this header compiles without the Windows SDK;
// descriptor handles and resource states are their plain integer values.
#pragma once

#include <hbao/HBAO.h>

#include <cstddef>

struct ID3D12Device;
struct ID3D12CommandQueue;
struct ID3D12GraphicsCommandList;
struct ID3D12Resource;
struct ID3D12DescriptorHeap;

namespace hbao::d3d12 {

// A range of a descriptor heap the application lends the context: baseIndex .. baseIndex+count-1.
// The context writes descriptors there as it records and never reads what was there before.
struct DescriptorHeapRange {
    ID3D12DescriptorHeap* heap = nullptr;
    uint32_t baseIndex = 0;
    uint32_t count = 0;
};

// How many descriptors of each range a context needs for `maxCallsInFlight` calls: each call
// writes its passes' tables into a part of the range of its own, so a call in flight never reads
// descriptors a later call rewrote.
uint32_t CbvSrvUavDescriptorCount(uint32_t maxCallsInFlight);
uint32_t RenderTargetViewCount(uint32_t maxCallsInFlight);

struct ContextCreateInfo {
    ID3D12Device* device = nullptr;
    // The one node (GPU of a linked adapter) the context's resources and pipelines live on.
    uint32_t nodeMask = 1;
    // D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV, shader-visible, at least
    // CbvSrvUavDescriptorCount(maxCallsInFlight) descriptors. RenderAO binds this heap.
    DescriptorHeapRange shaderVisibleCbvSrvUav;
    // D3D12_DESCRIPTOR_HEAP_TYPE_RTV, at least RenderTargetViewCount(maxCallsInFlight), where the
    // context writes the output's render target view when the output gives none; may be empty
    // when every output that goes through the graphics composite comes with its view.
    DescriptorHeapRange renderTargetViews;
    // Calls recorded before the GPU finishes the oldest one (views per frame times frames in
    // flight); sizes the ring of per-call constants, descriptors and timestamps.
    uint32_t maxCallsInFlight = 8;
    // Timestamps before the first pass and after each one (GetTimings); needs timestampQueue, the
    // queue the command lists run on, for its timestamp frequency.
    bool enableTimestamps = false;
    ID3D12CommandQueue* timestampQueue = nullptr;
    BlurPasses blurPasses = BlurPasses::Auto;
    CustomHeap heap;
    Version headerVersion = kHeaderVersion;
};

struct CpuDescriptorHandle {
    size_t ptr = 0;
};

// An input texture: a 2D (or 2D multisampled) resource. Its shader resource view, if given, must
// lie in a heap that is not shader-visible (the context copies it into its range); without one
// the context makes it from the resource's format (a typeless depth format is read as its depth:
// R32_TYPELESS as R32_FLOAT, R24G8_TYPELESS as R24_UNORM_X8_TYPELESS, ...).
struct Texture {
    ID3D12Resource* resource = nullptr;
    CpuDescriptorHandle shaderResourceView;
    uint32_t state = 0;  // the D3D12_RESOURCE_STATES every subresource is in on entry and exit
    TextureInfo info;
};

// A texture is absent (no second layer, no normals) when its resource is null. Each resource is
// checked against its info (D3D12 can be asked): one smaller than info says, of another sample
// count or not a 2D texture is refused, naming the field.
using InputData = InputDataOf<Texture>;

// The output. The compute passes write it when the resource allows unordered access, its format
// is R8G8B8A8_UNORM, R16G16B16A16_FLOAT or R32G32B32A32_FLOAT (or their typeless formats), it
// has one sample, the device loads those formats from typed UAVs, and the blend mode is not
// custom; otherwise the graphics composite writes it through a render target view (the one given
// here, else one the context makes in the lent RTV range), with the blend state, in every
// sample.
struct OutputTarget {
    ID3D12Resource* resource = nullptr;
    CpuDescriptorHandle renderTargetView;
    // The DXGI_FORMAT of renderTargetView, which the composite's pipeline is built for; 0
    // (UNKNOWN): the resource's format (a typeless one as UNORM or FLOAT).
    uint32_t renderTargetViewFormat = 0;
    uint32_t state = 0;
    TextureInfo info;
};
using OutputData = OutputDataOf<OutputTarget>;

class Context : public ContextBase {
public:
    using ContextBase::PreCreateTargets;
    // Records into a DIRECT command list (a COMPUTE one where no graphics composite runs). Each
    // input and the output are moved from their declared state to the state a pass needs and back
    // before the call returns. The command list is left with the lent heap bound and the root
    // signatures, pipeline state, viewport, scissor and render target of the last pass: the
    // application sets its own again. A failure records nothing.
    virtual Result RenderAO(ID3D12GraphicsCommandList* commandList, const InputData& input,
                            const Parameters& parameters, const OutputData& output) = 0;

protected:
    ~Context() override = default;
};

Result CreateContext(const ContextCreateInfo& createInfo, Context** context);

}  // namespace hbao::d3d12

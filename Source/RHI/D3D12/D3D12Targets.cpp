// The D3D12 context's internal targets: the textures and tile buffers of each target layout, kept
// in the core's target cache.
#include <cstring>
#include <vector>

#include "Core/ResultBuilder.h"
#include "RHI/D3D12/D3D12ContextImpl.h"
#include "RHI/D3D12/D3D12Conversions.h"

namespace hbao::d3d12 {

using core::Fail;
using core::Success;

Result ContextImpl::CreateTarget(const core::InternalTarget& desc, TargetTexture* texture) {
    texture->desc = desc;
    texture->format = dxgi::ToDxgiFormat(desc.format);
    D3D12_HEAP_PROPERTIES properties{};
    properties.Type = D3D12_HEAP_TYPE_DEFAULT;
    properties.CreationNodeMask = properties.VisibleNodeMask = info_.nodeMask;
    D3D12_RESOURCE_DESC resource{};
    resource.Dimension = D3D12_RESOURCE_DIMENSION_TEXTURE2D;
    resource.Width = desc.width;
    resource.Height = desc.height;
    resource.DepthOrArraySize = static_cast<UINT16>(desc.layers);
    resource.MipLevels = 1;
    resource.Format = texture->format;
    resource.SampleDesc.Count = 1;
    resource.Layout = D3D12_TEXTURE_LAYOUT_UNKNOWN;
    resource.Flags = D3D12_RESOURCE_FLAG_ALLOW_UNORDERED_ACCESS;
    const D3D12_RESOURCE_ALLOCATION_INFO allocation =
        device_->GetResourceAllocationInfo(info_.nodeMask, 1, &resource);
    // A new target starts in COMMON and the first call that uses it moves it to UNORDERED_ACCESS
    // by a barrier, where every call leaves it: vkd3d gives a texture its Vulkan layout at its
    // first barrier or copy, never at a first use through a descriptor table.
    texture->state = D3D12_RESOURCE_STATE_COMMON;
    const HRESULT hr = device_->CreateCommittedResource(
        &properties, D3D12_HEAP_FLAG_NONE, &resource, texture->state, nullptr,
        IidOf<ID3D12Resource>(), reinterpret_cast<void**>(&texture->resource));
    if (FAILED(hr)) {
        return Fail(Status::D3DResourceCreationFailed,
                    "CreateCommittedResource(%s, %ux%u x %u layers) returned HRESULT 0x%08x",
                    core::TargetName(desc.id), desc.width, desc.height, desc.layers,
                    static_cast<unsigned>(hr));
    }
    ++statistics_.imagesCreated;
    ++statistics_.memoryAllocations;
    texture->bytes = allocation.SizeInBytes;
    return Success();
}

Result ContextImpl::CreateTargetSet(const core::TargetLayout& layout, uint32_t tileCount,
                                    TargetSet* set) {
    set->tileCount = tileCount;
    if (tileCount > 0) {
        // Nearest at the largest key, farthest at the smallest, the coverage counters at zero:
        // copied over the tile buffer at the start of every call.
        set->tileBytes = core::TileBufferBytes(tileCount);
        Result r = CreateBuffer(D3D12_HEAP_TYPE_DEFAULT, set->tileBytes, true, "the tile ranges",
                                &set->tiles);
        if (!r) return r;
        r = CreateBuffer(D3D12_HEAP_TYPE_UPLOAD, set->tileBytes, false, "the tile reset",
                         &set->tileReset);
        if (!r) return r;
        uint32_t* words = nullptr;
        const D3D12_RANGE nothingRead{0, 0};
        const HRESULT hr = set->tileReset->Map(0, &nothingRead, reinterpret_cast<void**>(&words));
        if (FAILED(hr)) return HrFail("ID3D12Resource::Map (the tile reset)", hr);
        std::memset(words, 0xff, size_t{tileCount} * sizeof(uint32_t));
        std::memset(words + tileCount, 0, set->tileBytes - size_t{tileCount} * sizeof(uint32_t));
        set->tileReset->Unmap(0, nullptr);
    }
    set->textures.reserve(layout.count);
    for (uint32_t i = 0; i < layout.count; ++i) {
        set->textures.push_back(TargetTexture{});
        Result r = CreateTarget(layout.targets[i], &set->textures.back());
        if (!r) return r;
    }
    return Success();
}

void ContextImpl::DestroyTargets(TargetSet& set) {
    ReleaseComObject(set.tiles);
    ReleaseComObject(set.tileReset);
    for (TargetTexture& texture : set.textures)
        ReleaseComObject(texture.resource);
    set.textures.clear();
}

Result ContextImpl::FindOrCreateTargets(const core::TargetLayout& layout, uint32_t tileCount,
                                        Targets** targets) {
    // Checked before the cache can retire a set to make room for one that cannot be made. D3D12
    // has no query for the memory a device can give one set; the resource limits are fixed.
    const core::TargetLimits limits{D3D12_REQ_TEXTURE2D_U_OR_V_DIMENSION,
                                    "D3D12_REQ_TEXTURE2D_U_OR_V_DIMENSION",
                                    D3D12_REQ_TEXTURE2D_ARRAY_AXIS_DIMENSION,
                                    "D3D12_REQ_TEXTURE2D_ARRAY_AXIS_DIMENSION",
                                    ~0ull,
                                    "the device's memory"};
    const Result fits = core::CheckTargetLimits(layout, core::TileBufferBytes(tileCount), limits);
    if (!fits) return fits;
    return targets_.FindOrCreate(
        layout, tileCount, statistics_.renderCalls,
        [this](const core::TargetLayout& l, uint32_t tiles, TargetSet* set) {
            return CreateTargetSet(l, tiles, set);
        },
        [this](TargetSet& set) { DestroyTargets(set); }, targets);
}

// SM 5 has no multisampled UAVs, so a multisampled output always goes through the composite;
// every plan classifies tiles; the blur is fused unless asked otherwise (D3D12 says nothing of
// whether the adapter is a CPU, and group barriers are cheap on every GPU).
core::FrameDesc ContextImpl::Capabilities(bool computeWritesOutput) const {
    core::FrameDesc frame;
    frame.computeWritesMultisampledOutput = false;
    frame.computeWritesOutput = computeWritesOutput;
    frame.classifiesTiles = true;
    frame.fusedBlur = info_.blurPasses != BlurPasses::Two;
    return frame;
}

Result ContextImpl::PreCreateTargets(const Parameters& parameters, const PreCreateDesc& views) {
    // The views name no output format, but the three output formats are one of D3D12's sets for
    // typed UAV loads (a device supports loads of all or none), so compute either writes every
    // single-sampled output as RenderAO plans it, or none.
    const bool computeWritesOutput = typedUavLoads_[0] && typedUavLoads_[1] && typedUavLoads_[2];
    core::FrameSetup setup;
    Result r =
        core::PreparePreCreateFrame(parameters, views, Capabilities(computeWritesOutput), &setup);
    if (!r) return r;
    Targets* targets = nullptr;
    return FindOrCreateTargets(core::BuildTargetLayout(setup.plan), setup.plan.tileCount, &targets);
}

}  // namespace hbao::d3d12

// The D3D11 context's internal targets: the textures (each with its shader resource and unordered
// access views) and tile buffers of each target layout, kept in the core's target cache.
#include <cstring>
#include <vector>

#include "Core/ResultBuilder.h"
#include "RHI/D3D11/D3D11ContextImpl.h"
#include "RHI/D3D11/D3D11Conversions.h"

namespace hbao::d3d11 {

using core::Fail;
using core::Success;

Result ContextImpl::CreateTarget(const core::InternalTarget& desc, TargetTexture* texture) {
    texture->desc = desc;
    texture->format = dxgi::ToDxgiFormat(desc.format);
    D3D11_TEXTURE2D_DESC t{};
    t.Width = desc.width;
    t.Height = desc.height;
    t.MipLevels = 1;
    t.ArraySize = desc.layers;
    t.Format = texture->format;
    t.SampleDesc.Count = 1;
    t.Usage = D3D11_USAGE_DEFAULT;
    t.BindFlags = D3D11_BIND_SHADER_RESOURCE | D3D11_BIND_UNORDERED_ACCESS;
    HRESULT hr = device_->CreateTexture2D(&t, nullptr, &texture->texture);
    if (FAILED(hr)) {
        return Fail(Status::D3DResourceCreationFailed,
                    "CreateTexture2D(%s, %ux%u x %u layers) returned HRESULT 0x%08x",
                    core::TargetName(desc.id), desc.width, desc.height, desc.layers,
                    static_cast<unsigned>(hr));
    }
    ++statistics_.imagesCreated;
    ++statistics_.memoryAllocations;
    // D3D11 reports no allocation sizes: the texels, as the layout counts them.
    texture->bytes = desc.Bytes();
    // Every slot of a layered target declares an array (HBAOBindings.h), even with one layer.
    const bool array = core::IsLayered(desc.id);
    D3D11_SHADER_RESOURCE_VIEW_DESC read{};
    read.Format = texture->format;
    D3D11_UNORDERED_ACCESS_VIEW_DESC write{};
    write.Format = texture->format;
    if (array) {
        read.ViewDimension = D3D11_SRV_DIMENSION_TEXTURE2DARRAY;
        read.Texture2DArray.MipLevels = 1;
        read.Texture2DArray.ArraySize = desc.layers;
        write.ViewDimension = D3D11_UAV_DIMENSION_TEXTURE2DARRAY;
        write.Texture2DArray.ArraySize = desc.layers;
    } else {
        read.ViewDimension = D3D11_SRV_DIMENSION_TEXTURE2D;
        read.Texture2D.MipLevels = 1;
        write.ViewDimension = D3D11_UAV_DIMENSION_TEXTURE2D;
    }
    hr = device_->CreateShaderResourceView(texture->texture, &read, &texture->shaderResourceView);
    if (FAILED(hr)) return HrFail("CreateShaderResourceView (a target)", hr);
    hr =
        device_->CreateUnorderedAccessView(texture->texture, &write, &texture->unorderedAccessView);
    if (FAILED(hr)) return HrFail("CreateUnorderedAccessView (a target)", hr);
    return Success();
}

Result ContextImpl::CreateTargetSet(const core::TargetLayout& layout, uint32_t tileCount,
                                    TargetSet* set) {
    set->tileCount = tileCount;
    if (tileCount > 0) {
        set->tileBytes = core::TileBufferBytes(tileCount);
        if (set->tileBytes > D3D11_REQ_RESOURCE_SIZE_IN_MEGABYTES_EXPRESSION_A_TERM * 1048576ull) {
            return Fail(Status::D3DResourceCreationFailed,
                        "the tile ranges: %llu bytes, over D3D11's largest resource",
                        static_cast<unsigned long long>(set->tileBytes));
        }
        // Nearest at the largest key, farthest at the smallest, the coverage counters at zero:
        // copied over the tile buffer at the start of every call.
        std::vector<uint32_t> reset(set->tileBytes / sizeof(uint32_t), 0u);
        std::memset(reset.data(), 0xff, size_t{tileCount} * sizeof(uint32_t));
        D3D11_BUFFER_DESC desc{};
        desc.ByteWidth = static_cast<UINT>(set->tileBytes);
        // Both structured alike (StructuredBuffer<uint>, fixup_hlsl.py), as CopyResource needs.
        desc.MiscFlags = D3D11_RESOURCE_MISC_BUFFER_STRUCTURED;
        desc.StructureByteStride = sizeof(uint32_t);
        desc.Usage = D3D11_USAGE_IMMUTABLE;
        desc.BindFlags = D3D11_BIND_SHADER_RESOURCE;
        Result r = CreateBuffer(desc, reset.data(), "the tile reset", &set->tileReset);
        if (!r) return r;
        desc.Usage = D3D11_USAGE_DEFAULT;
        desc.BindFlags = D3D11_BIND_UNORDERED_ACCESS;
        r = CreateBuffer(desc, nullptr, "the tile ranges", &set->tiles);
        if (!r) return r;
        D3D11_UNORDERED_ACCESS_VIEW_DESC view{};
        view.Format = DXGI_FORMAT_UNKNOWN;
        view.ViewDimension = D3D11_UAV_DIMENSION_BUFFER;
        view.Buffer.NumElements = static_cast<UINT>(set->tileBytes / sizeof(uint32_t));
        const HRESULT hr = device_->CreateUnorderedAccessView(set->tiles, &view, &set->tilesView);
        if (FAILED(hr)) return HrFail("CreateUnorderedAccessView (the tile ranges)", hr);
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
    ReleaseComObject(set.tilesView);
    ReleaseComObject(set.tiles);
    ReleaseComObject(set.tileReset);
    for (TargetTexture& texture : set.textures) {
        ReleaseComObject(texture.unorderedAccessView);
        ReleaseComObject(texture.shaderResourceView);
        ReleaseComObject(texture.texture);
    }
    set.textures.clear();
}

Result ContextImpl::FindOrCreateTargets(const core::TargetLayout& layout, uint32_t tileCount,
                                        Targets** targets) {
    // Checked before the cache can retire a set to make room for one that cannot be made.
    const core::TargetLimits limits{D3D11_REQ_TEXTURE2D_U_OR_V_DIMENSION,
                                    "D3D11_REQ_TEXTURE2D_U_OR_V_DIMENSION",
                                    D3D11_REQ_TEXTURE2D_ARRAY_AXIS_DIMENSION,
                                    "D3D11_REQ_TEXTURE2D_ARRAY_AXIS_DIMENSION",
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

// Compute shader 5.0 has no multisampled UAVs, so a multisampled output always goes through the
// composite; every plan classifies tiles; the blur is fused unless asked otherwise (D3D11, like
// D3D12, says nothing of whether the adapter is a CPU).
core::FrameDesc ContextImpl::Capabilities(bool computeWritesOutput) const {
    core::FrameDesc frame;
    frame.computeWritesMultisampledOutput = false;
    frame.computeWritesOutput = computeWritesOutput;
    frame.classifiesTiles = true;
    frame.fusedBlur = info_.blurPasses != BlurPasses::Two;
    return frame;
}

Result ContextImpl::PreCreateTargets(const Parameters& parameters, const PreCreateDesc& views) {
    // The views name no output format: compute is taken to write the output where the device
    // loads all three output formats from typed UAVs, as RenderAO then plans it.
    const bool computeWritesOutput = typedUavLoads_[0] && typedUavLoads_[1] && typedUavLoads_[2];
    core::FrameSetup setup;
    Result r =
        core::PreparePreCreateFrame(parameters, views, Capabilities(computeWritesOutput), &setup);
    if (!r) return r;
    Targets* targets = nullptr;
    return FindOrCreateTargets(core::BuildTargetLayout(setup.plan), setup.plan.tileCount, &targets);
}

}  // namespace hbao::d3d11

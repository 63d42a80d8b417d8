// The D3D11 context's lifetime: creation (the device's feature level and typed UAV loads, the
// constant buffer, the sampler, timestamps, the coverage read-backs), the memory it reports, its
// timings and coverage, and its release.
#include <cstring>

#include "Core/ContextAllocation.h"
#include "Core/ResultBuilder.h"
#include "HBAOShared.h"
#include "RHI/D3D11/D3D11ContextImpl.h"
#include "RHI/D3D11/D3D11Conversions.h"

namespace hbao::d3d11 {

using core::Fail;
using core::Success;

TargetTexture* TargetSet::Find(core::TargetId id) {
    for (TargetTexture& texture : textures)
        if (texture.desc.id == id) return &texture;
    return nullptr;
}

const TargetTexture* TargetSet::Find(core::TargetId id) const {
    for (const TargetTexture& texture : textures)
        if (texture.desc.id == id) return &texture;
    return nullptr;
}

Result ContextImpl::Init(const ContextCreateInfo& info) {
    info_ = info;
    if (info.device == nullptr) return Fail(Status::NullArgument, "createInfo.device is null");
    if (static_cast<uint32_t>(info.blurPasses) > static_cast<uint32_t>(BlurPasses::Fused)) {
        return Fail(Status::ParameterOutOfRange, "createInfo.blurPasses = %u: not a BlurPasses",
                    static_cast<uint32_t>(info.blurPasses));
    }
    if (info.maxCallsInFlight == 0 || info.maxCallsInFlight > 4096) {
        return Fail(Status::ParameterOutOfRange,
                    "createInfo.maxCallsInFlight = %u: 1 to 4096 calls in flight",
                    info.maxCallsInFlight);
    }
    const D3D_FEATURE_LEVEL level = info.device->GetFeatureLevel();
    if (level < D3D_FEATURE_LEVEL_11_0) {
        return Fail(Status::D3DFeatureLevelNotSupported,
                    "createInfo.device has feature level 0x%x; the compute passes need 11_0 "
                    "(0xb000)",
                    static_cast<unsigned>(level));
    }
    device_ = info.device;
    device_->AddRef();

    // The compute passes read the output before they blend into it: a typed UAV load, which
    // feature level 11_0 guarantees for none of the output formats.
    for (int i = 0; i < dxgi::kOutputFormatCount; ++i) {
        D3D11_FEATURE_DATA_FORMAT_SUPPORT2 support{};
        support.InFormat = dxgi::OutputUavFormat(i);
        const HRESULT hr =
            device_->CheckFeatureSupport(D3D11_FEATURE_FORMAT_SUPPORT2, &support, sizeof(support));
        typedUavLoads_[i] = SUCCEEDED(hr) &&
                            (support.OutFormatSupport2 & D3D11_FORMAT_SUPPORT2_UAV_TYPED_LOAD) != 0;
    }
    // D3D11 keeps a released object alive while commands use it: a retired set goes at once.
    targets_.Init(0);

    D3D11_BUFFER_DESC constants{};
    constants.ByteWidth = (sizeof(shader::HBAOFrameConstants) + 15) / 16 * 16;
    constants.Usage = D3D11_USAGE_DYNAMIC;
    constants.BindFlags = D3D11_BIND_CONSTANT_BUFFER;
    constants.CPUAccessFlags = D3D11_CPU_ACCESS_WRITE;
    Result r = CreateBuffer(constants, nullptr, "the constants", &constants_);
    if (!r) return r;

    D3D11_SAMPLER_DESC sampler{};
    sampler.Filter = D3D11_FILTER_MIN_MAG_MIP_POINT;
    sampler.AddressU = sampler.AddressV = sampler.AddressW = D3D11_TEXTURE_ADDRESS_CLAMP;
    sampler.ComparisonFunc = D3D11_COMPARISON_NEVER;
    sampler.MaxLOD = D3D11_FLOAT32_MAX;
    HRESULT hr = device_->CreateSamplerState(&sampler, &sampler_);
    if (FAILED(hr)) return HrFail("CreateSamplerState", hr);

    r = CreateCoverageReadback();
    if (!r) return r;
    if (info.enableTimestamps) {
        r = CreateTimestamps();
        if (!r) return r;
    }
    return Success();
}

Result ContextImpl::CreateBuffer(const D3D11_BUFFER_DESC& desc, const void* initial,
                                 const char* what, ID3D11Buffer** buffer) {
    D3D11_SUBRESOURCE_DATA data{};
    data.pSysMem = initial;
    const HRESULT hr = device_->CreateBuffer(&desc, initial != nullptr ? &data : nullptr, buffer);
    if (FAILED(hr)) {
        return Fail(Status::D3DResourceCreationFailed,
                    "CreateBuffer(%u bytes for %s) returned HRESULT 0x%08x", desc.ByteWidth, what,
                    static_cast<unsigned>(hr));
    }
    ++statistics_.memoryAllocations;
    return Success();
}

Result ContextImpl::CreateCoverageReadback() {
    coverage_.Init(info_.maxCallsInFlight);
    D3D11_BUFFER_DESC desc{};
    desc.ByteWidth = core::CoverageRing::kWords * sizeof(uint32_t);
    desc.Usage = D3D11_USAGE_STAGING;
    desc.CPUAccessFlags = D3D11_CPU_ACCESS_READ;
    // Structured as the tile buffer it copies from is.
    desc.MiscFlags = D3D11_RESOURCE_MISC_BUFFER_STRUCTURED;
    desc.StructureByteStride = sizeof(uint32_t);
    coverageStaging_.assign(info_.maxCallsInFlight, nullptr);
    for (ID3D11Buffer*& staging : coverageStaging_) {
        Result r = CreateBuffer(desc, nullptr, "the coverage read-back", &staging);
        if (!r) return r;
    }
    return Success();
}

Result ContextImpl::CreateTimestamps() {
    timestamps_.Init(info_.maxCallsInFlight);
    stamps_.assign(timestamps_.QueryCount(), nullptr);
    disjoint_.assign(info_.maxCallsInFlight, nullptr);
    D3D11_QUERY_DESC desc{};
    desc.Query = D3D11_QUERY_TIMESTAMP;
    for (ID3D11Query*& query : stamps_) {
        const HRESULT hr = device_->CreateQuery(&desc, &query);
        if (FAILED(hr)) return HrFail("CreateQuery(D3D11_QUERY_TIMESTAMP)", hr);
    }
    desc.Query = D3D11_QUERY_TIMESTAMP_DISJOINT;
    for (ID3D11Query*& query : disjoint_) {
        const HRESULT hr = device_->CreateQuery(&desc, &query);
        if (FAILED(hr)) return HrFail("CreateQuery(D3D11_QUERY_TIMESTAMP_DISJOINT)", hr);
    }
    return Success();
}

Result ContextImpl::GetCallTimings(uint64_t call, PassTimings* timings) {
    if (timings == nullptr) return Fail(Status::NullArgument, "timings is null");
    *timings = PassTimings{};
    uint32_t first = 0, count = 0;
    if (!timestamps_.Enabled() || call >= statistics_.renderCalls ||
        !timestamps_.Find(call, &first, &count)) {
        return Success();
    }
    ID3D11DeviceContext* immediate = nullptr;
    device_->GetImmediateContext(&immediate);
    // S_FALSE: not ready. Nothing is flushed or waited for.
    D3D11_QUERY_DATA_TIMESTAMP_DISJOINT disjoint{};
    HRESULT hr = immediate->GetData(disjoint_[first / core::TimestampRing::kStampsPerCall],
                                    &disjoint, sizeof(disjoint), D3D11_ASYNC_GETDATA_DONOTFLUSH);
    uint64_t stamps[core::TimestampRing::kStampsPerCall];
    for (uint32_t i = 0; hr == S_OK && i < count; ++i)
        hr = immediate->GetData(stamps_[first + i], &stamps[i], sizeof(uint64_t),
                                D3D11_ASYNC_GETDATA_DONOTFLUSH);
    immediate->Release();
    if (FAILED(hr)) return HrFail("ID3D11DeviceContext::GetData (the timestamps)", hr);
    // A disjoint interval (the clock changed) gives no timings, as a call in flight does.
    if (hr != S_OK || disjoint.Disjoint || disjoint.Frequency == 0) return Success();
    timestamps_.Convert(call, stamps, 1e9 / static_cast<double>(disjoint.Frequency), ~0ull,
                        timings);
    return Success();
}

Result ContextImpl::GetTimings(PassTimings* timings) {
    return core::NewestReady(
        statistics_.renderCalls, info_.maxCallsInFlight, timings, "timings",
        [this](uint64_t call, PassTimings* t) { return GetCallTimings(call, t); });
}

Result ContextImpl::GetCallCoverage(uint64_t call, CoverageReport* coverage) {
    if (coverage == nullptr) return Fail(Status::NullArgument, "coverage is null");
    *coverage = CoverageReport{};
    uint32_t first = 0;
    if (call >= statistics_.renderCalls || !coverage_.Find(call, &first)) return Success();
    ID3D11Buffer* staging = coverageStaging_[first / core::CoverageRing::kWords];
    ID3D11DeviceContext* immediate = nullptr;
    device_->GetImmediateContext(&immediate);
    D3D11_MAPPED_SUBRESOURCE mapped{};
    const HRESULT hr =
        immediate->Map(staging, 0, D3D11_MAP_READ, D3D11_MAP_FLAG_DO_NOT_WAIT, &mapped);
    if (hr == DXGI_ERROR_WAS_STILL_DRAWING) {
        immediate->Release();
        return Success();  // in flight: not valid yet
    }
    if (FAILED(hr)) {
        immediate->Release();
        return HrFail("ID3D11DeviceContext::Map (the coverage read-back)", hr);
    }
    uint32_t words[core::CoverageRing::kWords];
    std::memcpy(words, mapped.pData, sizeof(words));
    immediate->Unmap(staging, 0);
    immediate->Release();
    coverage_.Convert(call, words, coverage);
    return Success();
}

Result ContextImpl::GetCoverage(CoverageReport* coverage) {
    return core::NewestReady(
        statistics_.renderCalls, info_.maxCallsInFlight, coverage, "coverage",
        [this](uint64_t call, CoverageReport* c) { return GetCallCoverage(call, c); });
}

uint64_t ContextImpl::GetAllocatedGpuMemoryBytes() const {
    uint64_t bytes = sizeof(shader::HBAOFrameConstants) + coverage_.Bytes();
    targets_.ForEachSet([&bytes](const TargetSet& set) {
        bytes += 2 * set.tileBytes;
        for (const TargetTexture& texture : set.textures)
            bytes += texture.bytes;
    });
    return bytes;
}

void ContextImpl::DestroyAll() {
    if (device_ == nullptr) return;
    targets_.Clear([this](TargetSet& set) { DestroyTargets(set); });
    for (CachedShader& s : shaders_)
        ReleaseComObject(s.shader);
    shaders_.clear();
    for (CachedPixelShader& s : compositePixels_)
        ReleaseComObject(s.shader);
    compositePixels_.clear();
    for (CachedBlend& b : compositeBlends_)
        ReleaseComObject(b.state);
    compositeBlends_.clear();
    ReleaseComObject(compositeVertex_);
    ReleaseComObject(compositeRasterizer_);
    ReleaseComObject(compositeDepth_);
    ReleaseComObject(outputView_.view);
    ReleaseComObject(outputView_.resource);
    for (ID3D11Query*& q : stamps_)
        ReleaseComObject(q);
    for (ID3D11Query*& q : disjoint_)
        ReleaseComObject(q);
    for (ID3D11Buffer*& b : coverageStaging_)
        ReleaseComObject(b);
    ReleaseComObject(constants_);
    ReleaseComObject(sampler_);
    ReleaseComObject(device_);
}

void ContextImpl::Release() {
    DestroyAll();
    core::DestroyContextObject(this, info_.heap);
}

const TargetSet* ContextImpl::lastTargets() const {
    const auto* entry = targets_.LastUsed();
    return entry != nullptr ? &entry->set : nullptr;
}

const TargetSet* LastTargetSet(const Context* context) {
    return static_cast<const ContextImpl*>(context)->lastTargets();
}

Result CreateContext(const ContextCreateInfo& createInfo, Context** context) {
    return core::CreateContextObject<ContextImpl>(createInfo, context);
}

}  // namespace hbao::d3d11

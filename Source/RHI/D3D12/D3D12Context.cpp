// The D3D12 context's lifetime: creation (device and lent-range checks, the root signature, the
// constant ring, timestamps, the stand-in buffer), the memory it reports, its timings and its
// release.
#include <algorithm>
#include <cstring>

#include "Core/ContextAllocation.h"
#include "Core/ResultBuilder.h"
#include "HBAOShared.h"
#include "RHI/D3D12/D3D12ContextImpl.h"
#include "RHI/D3D12/D3D12Conversions.h"

namespace hbao::d3d12 {

using core::Fail;
using core::Success;

uint32_t CbvSrvUavDescriptorCount(uint32_t maxCallsInFlight) {
    return maxCallsInFlight * core::PassPlan::kMaxPasses * core::kSlotCount;
}

uint32_t RenderTargetViewCount(uint32_t maxCallsInFlight) {
    return maxCallsInFlight;
}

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
    if (info.maxCallsInFlight == 0) {
        return Fail(Status::ParameterOutOfRange, "createInfo.maxCallsInFlight is 0");
    }
    // The descriptor ring must stay addressable with 32-bit indices.
    if (info.maxCallsInFlight > 4096) {
        return Fail(Status::ParameterOutOfRange,
                    "createInfo.maxCallsInFlight = %u: at most 4096 calls in flight",
                    info.maxCallsInFlight);
    }
    const uint32_t nodes = info.device->GetNodeCount();
    if (info.nodeMask == 0 || (info.nodeMask & (info.nodeMask - 1)) != 0 ||
        info.nodeMask >= (nodes >= 32 ? 0xffffffffu : 1u << nodes)) {
        return Fail(Status::D3D12InvalidNodeMask,
                    "createInfo.nodeMask = 0x%x: one bit, of the device's %u node(s)",
                    info.nodeMask, nodes);
    }
    if (info.enableTimestamps && info.timestampQueue == nullptr) {
        return Fail(
            Status::NullArgument,
            "createInfo.timestampQueue is null, but createInfo.enableTimestamps is set (its "
            "timestamp frequency converts the stamps)");
    }
    device_ = info.device;
    device_->AddRef();
    Result r =
        CheckLentRange(info.shaderVisibleCbvSrvUav, D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV,
                       CbvSrvUavDescriptorCount(info.maxCallsInFlight), "shaderVisibleCbvSrvUav");
    if (!r) return r;
    if (info.renderTargetViews.heap != nullptr) {
        r = CheckLentRange(info.renderTargetViews, D3D12_DESCRIPTOR_HEAP_TYPE_RTV,
                           RenderTargetViewCount(info.maxCallsInFlight), "renderTargetViews");
        if (!r) return r;
    }
    descriptorSize_ =
        device_->GetDescriptorHandleIncrementSize(D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV);
    rtvDescriptorSize_ = device_->GetDescriptorHandleIncrementSize(D3D12_DESCRIPTOR_HEAP_TYPE_RTV);
    lentCpu_ = info.shaderVisibleCbvSrvUav.heap->GetCPUDescriptorHandleForHeapStart();
    lentCpu_.ptr += SIZE_T{info.shaderVisibleCbvSrvUav.baseIndex} * descriptorSize_;
    lentGpu_ = info.shaderVisibleCbvSrvUav.heap->GetGPUDescriptorHandleForHeapStart();
    lentGpu_.ptr += UINT64{info.shaderVisibleCbvSrvUav.baseIndex} * descriptorSize_;
    if (info.renderTargetViews.heap != nullptr) {
        lentRtv_ = info.renderTargetViews.heap->GetCPUDescriptorHandleForHeapStart();
        lentRtv_.ptr += SIZE_T{info.renderTargetViews.baseIndex} * rtvDescriptorSize_;
    }

    // The compute passes read the output before they blend into it: a typed UAV load, which
    // D3D12 guarantees for none of the output formats. TypedUAVLoadAdditionalFormats covers all
    // three; a driver may also report a format on its own.
    D3D12_FEATURE_DATA_D3D12_OPTIONS options{};
    const bool additionalFormats = SUCCEEDED(device_->CheckFeatureSupport(
                                       D3D12_FEATURE_D3D12_OPTIONS, &options, sizeof(options))) &&
                                   options.TypedUAVLoadAdditionalFormats;
    for (int i = 0; i < 3; ++i) {
        D3D12_FEATURE_DATA_FORMAT_SUPPORT support{};
        support.Format = dxgi::OutputUavFormat(i);
        const HRESULT hr =
            device_->CheckFeatureSupport(D3D12_FEATURE_FORMAT_SUPPORT, &support, sizeof(support));
        typedUavLoads_[i] =
            additionalFormats ||
            (SUCCEEDED(hr) && (support.Support2 & D3D12_FORMAT_SUPPORT2_UAV_TYPED_LOAD) != 0);
    }
    // Targets of a layout no longer kept may still be read by command lists in flight.
    targets_.Init(info.maxCallsInFlight);
    r = CreateRootSignature();
    if (!r) return r;
    r = CreateConstantRing();
    if (!r) return r;
    r = CreateCoverageReadback();
    if (!r) return r;
    if (info.enableTimestamps) {
        r = CreateTimestamps();
        if (!r) return r;
    }
    return CreateBuffer(D3D12_HEAP_TYPE_DEFAULT, 256, true, "the stand-in buffer", &standInBuffer_);
}

Result ContextImpl::CheckLentRange(const DescriptorHeapRange& range,
                                   D3D12_DESCRIPTOR_HEAP_TYPE type, uint32_t needed,
                                   const char* field) {
    if (range.heap == nullptr)
        return Fail(Status::NullArgument, "createInfo.%s.heap is null", field);
    const D3D12_DESCRIPTOR_HEAP_DESC desc = range.heap->GetDesc();
    const bool shaderVisible = type == D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV;
    if (desc.Type != type) {
        return Fail(Status::D3D12InvalidHeapType,
                    "createInfo.%s.heap is of D3D12_DESCRIPTOR_HEAP_TYPE %d; expected %d (%s)",
                    field, static_cast<int>(desc.Type), static_cast<int>(type),
                    shaderVisible ? "CBV_SRV_UAV" : "RTV");
    }
    if (shaderVisible && (desc.Flags & D3D12_DESCRIPTOR_HEAP_FLAG_SHADER_VISIBLE) == 0) {
        return Fail(Status::D3D12InvalidHeapType,
                    "createInfo.%s.heap is not D3D12_DESCRIPTOR_HEAP_FLAG_SHADER_VISIBLE", field);
    }
    if (range.count < needed) {
        return Fail(Status::D3D12InsufficientDescriptors,
                    "createInfo.%s.count = %u; %u calls in flight need %u", field, range.count,
                    info_.maxCallsInFlight, needed);
    }
    if (uint64_t{range.baseIndex} + range.count > desc.NumDescriptors) {
        return Fail(Status::D3D12InsufficientDescriptors,
                    "createInfo.%s: baseIndex %u + count %u passes the heap's %u descriptors",
                    field, range.baseIndex, range.count, desc.NumDescriptors);
    }
    return Success();
}

Result ContextImpl::CreateBuffer(D3D12_HEAP_TYPE heap, uint64_t bytes, bool unorderedAccess,
                                 const char* what, ID3D12Resource** buffer) {
    D3D12_HEAP_PROPERTIES properties{};
    properties.Type = heap;
    properties.CreationNodeMask = properties.VisibleNodeMask = info_.nodeMask;
    D3D12_RESOURCE_DESC desc{};
    desc.Dimension = D3D12_RESOURCE_DIMENSION_BUFFER;
    desc.Width = bytes;
    desc.Height = 1;
    desc.DepthOrArraySize = 1;
    desc.MipLevels = 1;
    desc.SampleDesc.Count = 1;
    desc.Layout = D3D12_TEXTURE_LAYOUT_ROW_MAJOR;
    desc.Flags =
        unorderedAccess ? D3D12_RESOURCE_FLAG_ALLOW_UNORDERED_ACCESS : D3D12_RESOURCE_FLAG_NONE;
    // Upload heaps start in GENERIC_READ and readback heaps in COPY_DEST, for good; buffers of
    // the default heap in COMMON, where every call leaves them.
    const D3D12_RESOURCE_STATES state =
        heap == D3D12_HEAP_TYPE_UPLOAD     ? D3D12_RESOURCE_STATE_GENERIC_READ
        : heap == D3D12_HEAP_TYPE_READBACK ? D3D12_RESOURCE_STATE_COPY_DEST
                                           : D3D12_RESOURCE_STATE_COMMON;
    const HRESULT hr =
        device_->CreateCommittedResource(&properties, D3D12_HEAP_FLAG_NONE, &desc, state, nullptr,
                                         IidOf<ID3D12Resource>(), reinterpret_cast<void**>(buffer));
    if (FAILED(hr)) {
        return Fail(Status::D3DResourceCreationFailed,
                    "CreateCommittedResource(%llu-byte buffer for %s) returned HRESULT 0x%08x",
                    static_cast<unsigned long long>(bytes), what, static_cast<unsigned>(hr));
    }
    ++statistics_.memoryAllocations;
    return Success();
}

Result ContextImpl::CreateConstantRing() {
    constexpr uint64_t kAlign = D3D12_CONSTANT_BUFFER_DATA_PLACEMENT_ALIGNMENT;
    constantsStride_ = (sizeof(shader::HBAOFrameConstants) + kAlign - 1) / kAlign * kAlign;
    Result r = CreateBuffer(D3D12_HEAP_TYPE_UPLOAD, constantsStride_ * info_.maxCallsInFlight,
                            false, "the constant ring", &constants_);
    if (!r) return r;
    const D3D12_RANGE nothingRead{0, 0};
    const HRESULT hr =
        constants_->Map(0, &nothingRead, reinterpret_cast<void**>(&constantsMapped_));
    if (FAILED(hr)) return HrFail("ID3D12Resource::Map (the constant ring)", hr);
    return Success();
}

Result ContextImpl::CreateCoverageReadback() {
    coverage_.Init(info_.maxCallsInFlight);
    Result r = CreateBuffer(D3D12_HEAP_TYPE_READBACK, coverage_.Bytes(), false, "the coverage",
                            &coverageReadback_);
    if (!r) return r;
    const HRESULT hr =
        coverageReadback_->Map(0, nullptr, reinterpret_cast<void**>(&coverageMapped_));
    if (FAILED(hr)) return HrFail("ID3D12Resource::Map (the coverage)", hr);
    return Success();
}

Result ContextImpl::CreateTimestamps() {
    UINT64 frequency = 0;
    HRESULT hr = info_.timestampQueue->GetTimestampFrequency(&frequency);
    if (FAILED(hr)) return HrFail("ID3D12CommandQueue::GetTimestampFrequency", hr);
    if (frequency == 0) {
        return Fail(Status::MissingDeviceFeature,
                    "createInfo.timestampQueue has a timestamp frequency of 0");
    }
    timestampPeriodNs_ = 1e9 / static_cast<double>(frequency);
    timestamps_.Init(info_.maxCallsInFlight);
    D3D12_QUERY_HEAP_DESC heapDesc{};
    heapDesc.Type = D3D12_QUERY_HEAP_TYPE_TIMESTAMP;
    heapDesc.Count = timestamps_.QueryCount();
    heapDesc.NodeMask = info_.nodeMask;
    hr = device_->CreateQueryHeap(&heapDesc, IidOf<ID3D12QueryHeap>(),
                                  reinterpret_cast<void**>(&queries_));
    if (FAILED(hr)) return HrFail("CreateQueryHeap", hr);
    Result r = CreateBuffer(D3D12_HEAP_TYPE_READBACK, uint64_t{heapDesc.Count} * sizeof(uint64_t),
                            false, "the timestamps", &timestampReadback_);
    if (!r) return r;
    hr = timestampReadback_->Map(0, nullptr, reinterpret_cast<void**>(&timestampsMapped_));
    if (FAILED(hr)) return HrFail("ID3D12Resource::Map (the timestamps)", hr);
    std::memset(timestampsMapped_, 0, size_t{heapDesc.Count} * sizeof(uint64_t));
    return Success();
}

Result ContextImpl::GetCallTimings(uint64_t call, PassTimings* timings) {
    if (timings == nullptr) return Fail(Status::NullArgument, "timings is null");
    *timings = PassTimings{};
    uint32_t first = 0, count = 0;
    if (queries_ == nullptr || call >= statistics_.renderCalls ||
        !timestamps_.Find(call, &first, &count)) {
        return Success();
    }
    uint64_t stamps[core::TimestampRing::kStampsPerCall];
    for (uint32_t i = 0; i < count; ++i) {
        // A stamp still zero has not been resolved: the call is in flight.
        stamps[i] = reinterpret_cast<volatile const uint64_t*>(timestampsMapped_)[first + i];
        if (stamps[i] == 0) return Success();
    }
    timestamps_.Convert(call, stamps, timestampPeriodNs_, ~0ull, timings);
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
    if (call < statistics_.renderCalls) coverage_.ReadMapped(call, coverageMapped_, coverage);
    return Success();
}

Result ContextImpl::GetCoverage(CoverageReport* coverage) {
    return core::NewestReady(
        statistics_.renderCalls, info_.maxCallsInFlight, coverage, "coverage",
        [this](uint64_t call, CoverageReport* c) { return GetCallCoverage(call, c); });
}

uint64_t ContextImpl::GetAllocatedGpuMemoryBytes() const {
    uint64_t bytes = constantsStride_ * info_.maxCallsInFlight + coverage_.Bytes();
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
    for (CachedPipeline& p : pipelines_)
        ReleaseComObject(p.pipeline);
    pipelines_.clear();
    for (CachedCompositePipeline& p : compositePipelines_)
        ReleaseComObject(p.pipeline);
    compositePipelines_.clear();
    if (constantsMapped_ != nullptr) constants_->Unmap(0, nullptr);
    constantsMapped_ = nullptr;
    if (timestampsMapped_ != nullptr) {
        const D3D12_RANGE nothingWritten{0, 0};
        timestampReadback_->Unmap(0, &nothingWritten);
    }
    timestampsMapped_ = nullptr;
    if (coverageMapped_ != nullptr) {
        const D3D12_RANGE nothingWritten{0, 0};
        coverageReadback_->Unmap(0, &nothingWritten);
    }
    coverageMapped_ = nullptr;
    ReleaseComObject(coverageReadback_);
    ReleaseComObject(constants_);
    ReleaseComObject(timestampReadback_);
    ReleaseComObject(queries_);
    ReleaseComObject(standInBuffer_);
    ReleaseComObject(rootSignature_);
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

}  // namespace hbao::d3d12

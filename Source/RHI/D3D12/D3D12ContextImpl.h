// The D3D12 context: the core's pass plan recorded as compute dispatches (and the graphics
// composite) into the application's command list. The class is declared here and defined by
// concern, as the Vulkan backend's: D3D12Context.cpp (lifetime, memory, timings),
// D3D12Targets.cpp, D3D12Pipelines.cpp, D3D12Recording.cpp and D3D12Composite.cpp.
#pragma once

#include <hbao/D3D12.h>

#include <vector>

#include "Core/CoverageRing.h"
#include "Core/FrameSetup.h"
#include "Core/NewestReady.h"
#include "Core/PassBindings.h"
#include "Core/TargetCache.h"
#include "Core/TimestampRing.h"
#include "DXBCShaders.h"
#include "RHI/D3D12/D3D12Api.h"
#include "RHI/D3D12/D3D12Context.h"

namespace hbao::d3d12 {

// The application's resources a call reads or writes, once each (one resource may be given as
// two inputs), with the state the passes need them in: moved there on entry and back on exit.
struct ApplicationResources {
    static constexpr uint32_t kMax = 4;
    ID3D12Resource* resource[kMax] = {};
    D3D12_RESOURCE_STATES declared[kMax] = {};
    D3D12_RESOURCE_STATES used[kMax] = {};
    uint32_t count = 0;
    void Add(ID3D12Resource* r, D3D12_RESOURCE_STATES declaredState, D3D12_RESOURCE_STATES needed) {
        for (uint32_t i = 0; i < count; ++i)
            if (resource[i] == r) return;
        resource[count] = r;
        declared[count] = declaredState;
        used[count++] = needed;
    }
};

class ContextImpl final : public Context {
public:
    Result Init(const ContextCreateInfo& info);
    Result RenderAO(ID3D12GraphicsCommandList* commandList, const InputData& input,
                    const Parameters& parameters, const OutputData& output) override;
    using Context::PreCreateTargets;
    Result PreCreateTargets(const Parameters& parameters, const PreCreateDesc& views) override;
    uint64_t GetAllocatedGpuMemoryBytes() const override;
    ContextStatistics GetStatistics() const override { return statistics_; }
    Result GetTimings(PassTimings* timings) override;
    Result GetCallTimings(uint64_t call, PassTimings* timings) override;
    Result GetCoverage(CoverageReport* coverage) override;
    Result GetCallCoverage(uint64_t call, CoverageReport* coverage) override;
    void Release() override;

    const TargetSet* lastTargets() const;

private:
    using Targets = core::TargetCache<TargetSet>::Entry;
    // What a call learnt of one input or the output from its resource.
    struct ResourceFacts {
        D3D12_RESOURCE_DESC desc{};
        D3D12_RESOURCE_STATES declared = D3D12_RESOURCE_STATE_COMMON;
    };
    // What one call records with, all made or checked before its first command.
    struct CallResources {
        const core::FrameSetup* setup = nullptr;
        const InputData* input = nullptr;
        const OutputData* output = nullptr;
        Targets* targets = nullptr;
        ID3D12PipelineState* pipelines[core::PassPlan::kMaxPasses] = {};
        ResourceFacts depth, secondDepth, normals, target;
        ApplicationResources application;
        bool composite = false;             // the graphics composite writes the output
        DXGI_FORMAT outputUavFormat{};      // the compute passes' view of the output
        D3D12_CPU_DESCRIPTOR_HANDLE rtv{};  // the composite's
        ID3D12PipelineState* compositePipeline = nullptr;
        D3D12_GPU_VIRTUAL_ADDRESS constants = 0;
        uint32_t firstDescriptor = 0;  // this call's part of the lent range, from its base
        uint64_t call = 0;
    };

    // D3D12Context.cpp
    Result CheckLentRange(const DescriptorHeapRange& range, D3D12_DESCRIPTOR_HEAP_TYPE type,
                          uint32_t needed, const char* field);
    Result CreateBuffer(D3D12_HEAP_TYPE heap, uint64_t bytes, bool unorderedAccess,
                        const char* what, ID3D12Resource** buffer);
    Result CreateConstantRing();
    Result CreateTimestamps();
    Result CreateCoverageReadback();
    void DestroyAll();

    // D3D12Targets.cpp
    Result CreateTarget(const core::InternalTarget& desc, TargetTexture* texture);
    Result CreateTargetSet(const core::TargetLayout& layout, uint32_t tileCount, TargetSet* set);
    void DestroyTargets(TargetSet& set);
    Result FindOrCreateTargets(const core::TargetLayout& layout, uint32_t tileCount,
                               Targets** targets);
    core::FrameDesc Capabilities(bool computeWritesOutput) const;

    // D3D12Pipelines.cpp
    Result CreateRootSignature();
    Result GetComputePipeline(const dxbc::DxbcShader* shader, ID3D12PipelineState** out);
    Result PreparePipelines(CallResources& call);

    // D3D12Recording.cpp
    Result CheckArguments(ID3D12GraphicsCommandList* commandList, const InputData& input,
                          const OutputData& output, CallResources* call) const;
    Result CheckTexture(const Texture& texture, const char* field, Status sizeStatus,
                        Status samplesStatus, ResourceFacts* facts) const;
    bool ComputeWritesOutput(const ResourceFacts& output, DXGI_FORMAT* uavFormat) const;
    void RecordEntry(ID3D12GraphicsCommandList* list, const CallResources& call);
    void RecordPass(ID3D12GraphicsCommandList* list, const CallResources& call, uint32_t index);
    void RecordExit(ID3D12GraphicsCommandList* list, const CallResources& call);
    // Writes the pass's table (every slot) and moves its targets to the states it uses them in.
    D3D12_GPU_DESCRIPTOR_HANDLE WriteTable(ID3D12GraphicsCommandList* list,
                                           const CallResources& call, uint32_t index);
    void WriteSlot(const CallResources& call, const core::PassBinding* binding, uint32_t slot,
                   D3D12_CPU_DESCRIPTOR_HANDLE where);
    void WriteInputView(const Texture& texture, const ResourceFacts& facts,
                        D3D12_CPU_DESCRIPTOR_HANDLE where);
    void RecordTimestamp(ID3D12GraphicsCommandList* list, uint64_t call, core::PassKind kind);

    // D3D12Composite.cpp
    Result PrepareComposite(const OutputData& output, CallResources* call);
    Result CreateCompositePipeline(const dxbc::DxbcShader& vertex, const dxbc::DxbcShader& pixel,
                                   DXGI_FORMAT format, uint32_t samples,
                                   const D3D12_RENDER_TARGET_BLEND_DESC& blend,
                                   ID3D12PipelineState** pipeline);
    void RecordComposite(ID3D12GraphicsCommandList* list, const CallResources& call,
                         D3D12_GPU_DESCRIPTOR_HANDLE table);

    ContextCreateInfo info_{};
    ID3D12Device* device_ = nullptr;
    ContextStatistics statistics_{};
    bool typedUavLoads_[3] = {};  // RGBA8_UNORM, RGBA16_FLOAT, RGBA32_FLOAT (OutputFormatIndex)
    uint32_t descriptorSize_ = 0, rtvDescriptorSize_ = 0;
    D3D12_CPU_DESCRIPTOR_HANDLE lentCpu_{};
    D3D12_GPU_DESCRIPTOR_HANDLE lentGpu_{};
    D3D12_CPU_DESCRIPTOR_HANDLE lentRtv_{};

    // One root signature for every pass, compute and graphics, from the core's slot table.
    ID3D12RootSignature* rootSignature_ = nullptr;
    struct CachedPipeline {
        const unsigned char* code;  // the DXBC entry's bytes: one pipeline per distinct code
        ID3D12PipelineState* pipeline;
    };
    std::vector<CachedPipeline> pipelines_;
    struct CachedCompositePipeline {
        const unsigned char* pixel;  // the pixel stage's DXBC (one per render mask)
        DXGI_FORMAT format;
        uint32_t samples;
        D3D12_RENDER_TARGET_BLEND_DESC blend;
        ID3D12PipelineState* pipeline;
    };
    std::vector<CachedCompositePipeline> compositePipelines_;

    // The constant ring: one 256-byte-aligned slot per call in flight, persistently mapped.
    ID3D12Resource* constants_ = nullptr;
    uint8_t* constantsMapped_ = nullptr;
    uint64_t constantsStride_ = 0;

    core::TargetCache<TargetSet> targets_;
    // Bound where a pass's slot takes a buffer it does not use (textures take null views).
    ID3D12Resource* standInBuffer_ = nullptr;

    // Timestamps: the core's ring over one query heap, resolved into a mapped readback buffer. A
    // slot's stamps are zeroed when its call is recorded (its previous call is finished: the
    // calls-in-flight contract), so nonzero stamps are the GPU's and a call is ready when all are.
    core::TimestampRing timestamps_;
    ID3D12QueryHeap* queries_ = nullptr;
    ID3D12Resource* timestampReadback_ = nullptr;
    uint64_t* timestampsMapped_ = nullptr;
    double timestampPeriodNs_ = 1.0;

    // Coverage: the core's ring in a mapped readback buffer, its slots marked unwritten when their
    // calls are recorded (core::CoverageRing).
    core::CoverageRing coverage_;
    ID3D12Resource* coverageReadback_ = nullptr;
    uint32_t* coverageMapped_ = nullptr;
};

}  // namespace hbao::d3d12

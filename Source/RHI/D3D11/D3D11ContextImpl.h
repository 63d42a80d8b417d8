// The D3D11 context: the core's pass plan run as compute dispatches (and the graphics composite)
// on the application's device context, whose state it saves and restores (D3D11StateGuard.h). The
// class is declared here and defined by concern, as the D3D12 backend's: D3D11Context.cpp
// (lifetime, memory, timings, coverage), D3D11Targets.cpp, D3D11Pipelines.cpp,
// D3D11Recording.cpp and D3D11Composite.cpp.
#pragma once

#include <hbao/D3D11.h>

#include <vector>

#include "Core/CoverageRing.h"
#include "Core/FrameSetup.h"
#include "Core/NewestReady.h"
#include "Core/PassBindings.h"
#include "Core/TargetCache.h"
#include "Core/TimestampRing.h"
#include "DXBCShaders.h"
#include "RHI/D3D11/D3D11Api.h"
#include "RHI/D3D11/D3D11Context.h"

namespace hbao::d3d11 {

class ContextImpl final : public Context {
public:
    Result Init(const ContextCreateInfo& info);
    Result RenderAO(ID3D11DeviceContext* deviceContext, const InputData& input,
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
    // What a call learnt of one input or the output from its view and resource.
    struct ViewFacts {
        ID3D11Resource* resource = nullptr;  // not a reference of the context's
        D3D11_TEXTURE2D_DESC desc{};
    };
    // The unordered access view the compute passes write an output texture through: made on the
    // first call that writes the texture, kept with a reference to it (so that its address names
    // it) until another texture takes its place.
    struct OutputView {
        ID3D11Resource* resource = nullptr;
        ID3D11UnorderedAccessView* view = nullptr;
    };
    // What one call runs with, all made or checked before its first command.
    struct CallResources {
        const core::FrameSetup* setup = nullptr;
        const InputData* input = nullptr;
        const OutputData* output = nullptr;
        Targets* targets = nullptr;
        ID3D11ComputeShader* shaders[core::PassPlan::kMaxPasses] = {};
        ViewFacts depth, secondDepth, normals, target;
        bool composite = false;  // the graphics composite writes the output
        ID3D11UnorderedAccessView* outputView = nullptr;
        ID3D11PixelShader* compositePixel = nullptr;
        ID3D11BlendState* compositeBlend = nullptr;
        uint64_t call = 0;
    };

    // D3D11Context.cpp
    Result CreateBuffer(const D3D11_BUFFER_DESC& desc, const void* initial, const char* what,
                        ID3D11Buffer** buffer);
    Result CreateTimestamps();
    Result CreateCoverageReadback();
    void DestroyAll();

    // D3D11Targets.cpp
    Result CreateTarget(const core::InternalTarget& desc, TargetTexture* texture);
    Result CreateTargetSet(const core::TargetLayout& layout, uint32_t tileCount, TargetSet* set);
    void DestroyTargets(TargetSet& set);
    Result FindOrCreateTargets(const core::TargetLayout& layout, uint32_t tileCount,
                               Targets** targets);
    core::FrameDesc Capabilities(bool computeWritesOutput) const;

    // D3D11Pipelines.cpp
    Result GetComputeShader(const dxbc::DxbcShader* shader, ID3D11ComputeShader** out);
    Result PrepareShaders(CallResources& call);

    // D3D11Recording.cpp
    Result CheckArguments(ID3D11DeviceContext* deviceContext, const InputData& input,
                          const OutputData& output, CallResources* call) const;
    Result CheckView(ID3D11View* view, const TextureInfo& info, const char* field,
                     Status sizeStatus, Status samplesStatus, ViewFacts* facts) const;
    bool ComputeWritesOutput(const ViewFacts& output, DXGI_FORMAT viewFormat) const;
    Result PrepareOutputView(CallResources* call);
    void RunPass(ID3D11DeviceContext* context, const CallResources& call, uint32_t index);
    void BindPass(ID3D11DeviceContext* context, const CallResources& call, uint32_t index);
    void Timestamp(ID3D11DeviceContext* context, uint32_t query);

    // D3D11Composite.cpp
    Result PrepareComposite(CallResources* call);
    void RunComposite(ID3D11DeviceContext* context, const CallResources& call);

    ContextCreateInfo info_{};
    ID3D11Device* device_ = nullptr;
    ContextStatistics statistics_{};
    bool typedUavLoads_[3] = {};  // RGBA8_UNORM, RGBA16_FLOAT, RGBA32_FLOAT (OutputFormatIndex)

    struct CachedShader {
        const unsigned char* code;  // the DXBC entry's bytes: one shader per distinct code
        ID3D11ComputeShader* shader;
    };
    std::vector<CachedShader> shaders_;
    // The composite: one vertex shader, a pixel shader per render mask, a blend state per blend.
    ID3D11VertexShader* compositeVertex_ = nullptr;
    struct CachedPixelShader {
        const unsigned char* code;
        ID3D11PixelShader* shader;
    };
    std::vector<CachedPixelShader> compositePixels_;
    struct CachedBlend {
        D3D11_RENDER_TARGET_BLEND_DESC desc;
        ID3D11BlendState* state;
    };
    std::vector<CachedBlend> compositeBlends_;
    ID3D11RasterizerState* compositeRasterizer_ = nullptr;
    ID3D11DepthStencilState* compositeDepth_ = nullptr;

    // The constants: one dynamic buffer, rewritten (discarded) by every call; the runtime gives
    // each call its own copy, so no ring is needed.
    ID3D11Buffer* constants_ = nullptr;
    ID3D11SamplerState* sampler_ = nullptr;  // point, clamp: every sampled slot's
    OutputView outputView_;

    core::TargetCache<TargetSet> targets_;

    // Timestamps: the core's ring over D3D11 timestamp queries, each call's inside a disjoint
    // query of its own, read with D3D11_ASYNC_GETDATA_DONOTFLUSH (never waiting).
    core::TimestampRing timestamps_;
    std::vector<ID3D11Query*> stamps_;
    std::vector<ID3D11Query*> disjoint_;

    // Coverage: the core's ring, each slot a staging buffer of its own that the call's counters
    // are copied into, mapped with D3D11_MAP_FLAG_DO_NOT_WAIT when read.
    core::CoverageRing coverage_;
    std::vector<ID3D11Buffer*> coverageStaging_;
};

}  // namespace hbao::d3d11

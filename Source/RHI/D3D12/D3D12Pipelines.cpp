// The D3D12 context's pipelines: the one root signature (D3D12RootSignature.h), and one compute
// pipeline state per DXBC the passes run, found in the prebuilt table by the variant and switch
// values every backend computes.
#include <cstdio>

#include "Core/ResultBuilder.h"
#include "Core/ShaderVariants.h"
#include "RHI/D3D12/D3D12ContextImpl.h"
#include "RHI/D3D12/D3D12Conversions.h"
#include "RHI/D3D12/D3D12RootSignature.h"

namespace hbao::d3d12 {

using core::Fail;
using core::Success;

Result ContextImpl::CreateRootSignature() {
    return CreateSlotRootSignature(device_, info_.nodeMask, &rootSignature_);
}

Result ContextImpl::GetComputePipeline(const dxbc::DxbcShader* shader, ID3D12PipelineState** out) {
    for (const CachedPipeline& cached : pipelines_) {
        if (cached.code == shader->code) {
            *out = cached.pipeline;
            return Success();
        }
    }
    D3D12_COMPUTE_PIPELINE_STATE_DESC desc{};
    desc.pRootSignature = rootSignature_;
    desc.CS = {shader->code, shader->size};
    desc.NodeMask = info_.nodeMask;
    ID3D12PipelineState* pipeline = nullptr;
    const HRESULT hr = device_->CreateComputePipelineState(&desc, IidOf<ID3D12PipelineState>(),
                                                           reinterpret_cast<void**>(&pipeline));
    if (FAILED(hr)) return HrFail("CreateComputePipelineState", hr);
    ++statistics_.pipelinesCreated;
    pipelines_.push_back({shader->code, pipeline});
    *out = pipeline;
    return Success();
}

// Each compute pass's DXBC: D3D has no specialisation constants, so the switch values pick one
// of the prebuilt codes. A combination of parameters the build did not make is refused, naming
// the pass, its variant and the switch values.
Result ContextImpl::PreparePipelines(CallResources& call) {
    const core::PassPlan& plan = call.setup->plan;
    // The qualifier only matters to a pass that stores the output; the others' code is the same
    // for every format (the build checks that the switches it is looked up on are all it reads).
    const int formatIndex = call.composite ? 0 : dxgi::OutputFormatIndex(call.target.desc.Format);
    const char* qualifier = dxgi::OutputQualifier(formatIndex);
    const bool msaaInput = call.input->depthTexture.info.sampleCount > 1;
    for (uint32_t i = 0; i < plan.count; ++i) {
        const core::PlannedPass& pass = plan.passes[i];
        call.pipelines[i] = nullptr;
        const core::PassShader shader = core::ShaderFor(pass.kind);
        if (shader.name == nullptr) continue;  // the composite: a graphics pipeline of its own
        char variant[core::kVariantNameSize];
        core::ShaderVariantName(shader, qualifier, msaaInput, false, variant);
        const core::SwitchValues values = core::PassSwitchValues(plan.features, pass);
        const dxbc::DxbcShader* code = dxbc::FindDxbc(variant, values.values);
        if (code == nullptr) {
            char listed[128] = {};
            int used = 0;
            for (uint32_t s = 0; s < core::kSwitchCount && used < 120; ++s)
                used += std::snprintf(listed + used, sizeof(listed) - size_t(used), " %u=%d", s,
                                      values.values[s]);
            return Fail(Status::ParameterOutOfRange,
                        "%s: no prebuilt DXBC of %s for switches%s (Shaders/D3D/"
                        "PrebuiltSwitches.txt lists the combinations built)",
                        core::PassName(pass.kind), variant, listed);
        }
        Result r = GetComputePipeline(code, &call.pipelines[i]);
        if (!r) return r;
    }
    return Success();
}

}  // namespace hbao::d3d12

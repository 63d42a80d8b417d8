// The D3D12 context's pipelines: the one root signature (D3D12RootSignature.h), and one compute
// pipeline state per DXBC the passes run, found in the prebuilt table by the variant and switch
// values every backend computes.
#include "Core/ResultBuilder.h"
#include "RHI/D3D12/D3D12ContextImpl.h"
#include "RHI/D3D12/D3D12Conversions.h"
#include "RHI/D3D12/D3D12RootSignature.h"
#include "RHI/DXGI/DXBCLookup.h"

namespace hbao::d3d12 {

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

// Each compute pass's DXBC (RHI/DXGI/DXBCLookup.h), and its pipeline state.
Result ContextImpl::PreparePipelines(CallResources& call) {
    const core::PassPlan& plan = call.setup->plan;
    const int formatIndex = call.composite ? 0 : dxgi::OutputFormatIndex(call.target.desc.Format);
    const bool msaaInput = call.input->depthTexture.info.sampleCount > 1;
    for (uint32_t i = 0; i < plan.count; ++i) {
        call.pipelines[i] = nullptr;
        const dxbc::DxbcShader* code = nullptr;
        Result r = dxgi::FindPassDxbc(plan, i, formatIndex, msaaInput, &code);
        if (!r) return r;
        if (code == nullptr) continue;  // the composite: shaders of its own
        r = GetComputePipeline(code, &call.pipelines[i]);
        if (!r) return r;
    }
    return Success();
}

}  // namespace hbao::d3d12

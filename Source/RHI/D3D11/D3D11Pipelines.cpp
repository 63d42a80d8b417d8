// The D3D11 context's compute shaders: one per DXBC the passes run, found in the prebuilt table
// (the same DXBC as D3D12's) by the variant and switch values every backend computes.
#include "Core/ResultBuilder.h"
#include "RHI/D3D11/D3D11ContextImpl.h"
#include "RHI/D3D11/D3D11Conversions.h"
#include "RHI/DXGI/DXBCLookup.h"

namespace hbao::d3d11 {

using core::Success;

Result ContextImpl::GetComputeShader(const dxbc::DxbcShader* shader, ID3D11ComputeShader** out) {
    for (const CachedShader& cached : shaders_) {
        if (cached.code == shader->code) {
            *out = cached.shader;
            return Success();
        }
    }
    ID3D11ComputeShader* created = nullptr;
    const HRESULT hr = device_->CreateComputeShader(shader->code, shader->size, nullptr, &created);
    if (FAILED(hr)) return HrFail("CreateComputeShader", hr);
    ++statistics_.pipelinesCreated;
    shaders_.push_back({shader->code, created});
    *out = created;
    return Success();
}

// Each compute pass's DXBC (RHI/DXGI/DXBCLookup.h), and its compute shader.
Result ContextImpl::PrepareShaders(CallResources& call) {
    const core::PassPlan& plan = call.setup->plan;
    const int formatIndex = call.composite ? 0 : dxgi::OutputFormatIndex(call.target.desc.Format);
    const bool msaaInput = call.input->depthTexture.info.sampleCount > 1;
    for (uint32_t i = 0; i < plan.count; ++i) {
        call.shaders[i] = nullptr;
        const dxbc::DxbcShader* code = nullptr;
        Result r = dxgi::FindPassDxbc(plan, i, formatIndex, msaaInput, &code);
        if (!r) return r;
        if (code == nullptr) continue;  // the composite: shaders of its own
        r = GetComputeShader(code, &call.shaders[i]);
        if (!r) return r;
    }
    return Success();
}

}  // namespace hbao::d3d11

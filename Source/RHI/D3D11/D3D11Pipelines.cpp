// The D3D11 context's compute shaders: one per DXBC the passes run, found in the prebuilt table
// (the same DXBC as D3D12's) by the variant and switch values every backend computes.
#include <cstdio>

#include "Core/ResultBuilder.h"
#include "Core/ShaderVariants.h"
#include "RHI/D3D11/D3D11ContextImpl.h"
#include "RHI/D3D11/D3D11Conversions.h"

namespace hbao::d3d11 {

using core::Fail;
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

// Each compute pass's DXBC: D3D has no specialisation constants, so the switch values pick one
// of the prebuilt codes. A combination of parameters the build did not make is refused, naming
// the pass, its variant and the switch values.
Result ContextImpl::PrepareShaders(CallResources& call) {
    const core::PassPlan& plan = call.setup->plan;
    // The qualifier only matters to a pass that stores the output; the others' code is the same
    // for every format (the build checks that the switches it is looked up on are all it reads).
    const int formatIndex = call.composite ? 0 : dxgi::OutputFormatIndex(call.target.desc.Format);
    const char* qualifier = dxgi::OutputQualifier(formatIndex);
    const bool msaaInput = call.input->depthTexture.info.sampleCount > 1;
    for (uint32_t i = 0; i < plan.count; ++i) {
        const core::PlannedPass& pass = plan.passes[i];
        call.shaders[i] = nullptr;
        const core::PassShader shader = core::ShaderFor(pass.kind);
        if (shader.name == nullptr) continue;  // the composite: shaders of its own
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
        Result r = GetComputeShader(code, &call.shaders[i]);
        if (!r) return r;
    }
    return Success();
}

}  // namespace hbao::d3d11

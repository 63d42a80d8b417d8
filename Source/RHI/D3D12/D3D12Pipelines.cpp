// The D3D12 context's pipelines: the one root signature built from the core's slot table, and one
// compute pipeline state per DXBC the passes run, found in the prebuilt table by the variant and
// switch values every backend computes.
#include <cstdio>

#include "Core/ResultBuilder.h"
#include "Core/ShaderVariants.h"
#include "RHI/D3D12/D3D12ContextImpl.h"
#include "RHI/D3D12/D3D12Conversions.h"

namespace hbao::d3d12 {

using core::Fail;
using core::Success;

namespace {

D3D12_DESCRIPTOR_RANGE_TYPE RangeTypeOf(core::SlotAccess access) {
    switch (access) {
        case core::SlotAccess::UniformBuffer:
            return D3D12_DESCRIPTOR_RANGE_TYPE_CBV;
        case core::SlotAccess::Sampled:
            return D3D12_DESCRIPTOR_RANGE_TYPE_SRV;
        case core::SlotAccess::StorageImage:
        case core::SlotAccess::StorageBuffer:
            break;
    }
    return D3D12_DESCRIPTOR_RANGE_TYPE_UAV;
}

}  // namespace

// One descriptor table whose entry i is slot i: consecutive slots of one descriptor type form
// one range, each at register = slot (the shaders' registers are their Vulkan bindings, as
// spirv-cross numbers them). A point, clamp-to-edge static sampler sits at s<slot> beside every
// sampled slot, as spirv-cross declares one beside each texture; the shaders only texelFetch.
Result ContextImpl::CreateRootSignature() {
    D3D12_DESCRIPTOR_RANGE ranges[core::kSlotCount];
    D3D12_STATIC_SAMPLER_DESC samplers[core::kSlotCount];
    UINT rangeCount = 0, samplerCount = 0;
    for (uint32_t slot = 0; slot < core::kSlotCount; ++slot) {
        const core::SlotInfo& info = core::Slot(slot);
        const D3D12_DESCRIPTOR_RANGE_TYPE type = RangeTypeOf(info.access);
        if (rangeCount > 0 && ranges[rangeCount - 1].RangeType == type) {
            ++ranges[rangeCount - 1].NumDescriptors;
        } else {
            ranges[rangeCount++] = {type, 1, slot, 0, slot};
        }
        if (info.access == core::SlotAccess::Sampled) {
            D3D12_STATIC_SAMPLER_DESC& s = samplers[samplerCount++];
            s = {};
            s.Filter = D3D12_FILTER_MIN_MAG_MIP_POINT;
            s.AddressU = s.AddressV = s.AddressW = D3D12_TEXTURE_ADDRESS_MODE_CLAMP;
            s.ComparisonFunc = D3D12_COMPARISON_FUNC_NEVER;
            s.MaxLOD = D3D12_FLOAT32_MAX;
            s.ShaderRegister = slot;
            s.ShaderVisibility = D3D12_SHADER_VISIBILITY_ALL;
        }
    }
    D3D12_ROOT_PARAMETER table{};
    table.ParameterType = D3D12_ROOT_PARAMETER_TYPE_DESCRIPTOR_TABLE;
    table.DescriptorTable.NumDescriptorRanges = rangeCount;
    table.DescriptorTable.pDescriptorRanges = ranges;
    table.ShaderVisibility = D3D12_SHADER_VISIBILITY_ALL;
    D3D12_ROOT_SIGNATURE_DESC desc{};
    desc.NumParameters = 1;
    desc.pParameters = &table;
    desc.NumStaticSamplers = samplerCount;
    desc.pStaticSamplers = samplers;
    ID3DBlob* blob = nullptr;
    ID3DBlob* error = nullptr;
    HRESULT hr = D3D12SerializeRootSignature(&desc, D3D_ROOT_SIGNATURE_VERSION_1, &blob, &error);
    ReleaseComObject(error);
    if (FAILED(hr)) return HrFail("D3D12SerializeRootSignature", hr);
    hr = device_->CreateRootSignature(info_.nodeMask, blob->GetBufferPointer(),
                                      blob->GetBufferSize(), IidOf<ID3D12RootSignature>(),
                                      reinterpret_cast<void**>(&rootSignature_));
    ReleaseComObject(blob);
    if (FAILED(hr)) return HrFail("CreateRootSignature", hr);
    return Success();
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
    const int formatIndex = call.composite ? 0 : OutputFormatIndex(call.target.desc.Format);
    const char* qualifier = OutputQualifier(formatIndex);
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

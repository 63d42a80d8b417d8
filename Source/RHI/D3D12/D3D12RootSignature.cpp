#include "RHI/D3D12/D3D12RootSignature.h"

#include "Core/PassBindings.h"
#include "Core/ResultBuilder.h"
#include "RHI/D3D12/D3D12Conversions.h"

namespace hbao::d3d12 {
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

Result CreateSlotRootSignature(ID3D12Device* device, uint32_t nodeMask,
                               ID3D12RootSignature** rootSignature) {
    D3D12_DESCRIPTOR_RANGE ranges[core::kSlotCount];
    D3D12_STATIC_SAMPLER_DESC samplers[core::kSlotCount];
    UINT rangeCount = 0, samplerCount = 0;
    for (uint32_t slot = 0; slot < core::kSlotCount; ++slot) {
        const core::SlotInfo& info = core::Slot(slot);
        const D3D12_DESCRIPTOR_RANGE_TYPE type = RangeTypeOf(info.access);
        const uint32_t shaderRegister = core::D3DRegister(info);
        D3D12_DESCRIPTOR_RANGE* last = rangeCount > 0 ? &ranges[rangeCount - 1] : nullptr;
        if (last != nullptr && last->RangeType == type &&
            last->BaseShaderRegister + last->NumDescriptors == shaderRegister) {
            ++last->NumDescriptors;
        } else {
            ranges[rangeCount++] = {type, 1, shaderRegister, 0, slot};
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
    hr = device->CreateRootSignature(nodeMask, blob->GetBufferPointer(), blob->GetBufferSize(),
                                     IidOf<ID3D12RootSignature>(),
                                     reinterpret_cast<void**>(rootSignature));
    ReleaseComObject(blob);
    if (FAILED(hr)) return HrFail("CreateRootSignature", hr);
    return core::Success();
}

}  // namespace hbao::d3d12

// The D3D12 context's graphics composite, for what the compute passes cannot write: a custom
// blend state, a multisampled output (SM 5 has no multisampled UAVs) and an output the compute
// passes cannot store to (no unordered access, another format, or no typed UAV loads of it). A
// full-screen triangle with the output's blend state, one pipeline per render target format,
// sample count and blend, all kept.
#include "Core/ResultBuilder.h"
#include "Core/ShaderVariants.h"
#include "RHI/D3D12/D3D12ContextImpl.h"
#include "RHI/D3D12/D3D12Conversions.h"

namespace hbao::d3d12 {

using core::Fail;
using core::Success;

namespace {

bool SameBlend(const D3D12_RENDER_TARGET_BLEND_DESC& a, const D3D12_RENDER_TARGET_BLEND_DESC& b) {
    return a.BlendEnable == b.BlendEnable && a.LogicOpEnable == b.LogicOpEnable &&
           a.SrcBlend == b.SrcBlend && a.DestBlend == b.DestBlend && a.BlendOp == b.BlendOp &&
           a.SrcBlendAlpha == b.SrcBlendAlpha && a.DestBlendAlpha == b.DestBlendAlpha &&
           a.BlendOpAlpha == b.BlendOpAlpha && a.LogicOp == b.LogicOp &&
           a.RenderTargetWriteMask == b.RenderTargetWriteMask;
}

}  // namespace

Result ContextImpl::PrepareComposite(const OutputData& output, CallResources* call) {
    const D3D12_RESOURCE_DESC& desc = call->target.desc;
    if ((desc.Flags & D3D12_RESOURCE_FLAG_ALLOW_RENDER_TARGET) == 0) {
        return Fail(Status::UnsupportedTextureFormat,
                    "output.target.resource: the graphics composite writes this output (a custom "
                    "blend, %u samples, or no unordered access of R8G8B8A8_UNORM, "
                    "R16G16B16A16_FLOAT or R32G32B32A32_FLOAT with typed loads), which needs "
                    "D3D12_RESOURCE_FLAG_ALLOW_RENDER_TARGET",
                    desc.SampleDesc.Count);
    }
    const DXGI_FORMAT format = output.target.renderTargetViewFormat != 0
                                   ? static_cast<DXGI_FORMAT>(output.target.renderTargetViewFormat)
                                   : dxgi::RenderTargetFormat(desc.Format);
    if (output.target.renderTargetView.ptr != 0) {
        call->rtv.ptr = output.target.renderTargetView.ptr;
    } else {
        if (info_.renderTargetViews.heap == nullptr) {
            return Fail(Status::D3D12InsufficientDescriptors,
                        "output.target.renderTargetView is 0, and createInfo.renderTargetViews "
                        "lends no range to make one in");
        }
        // This call's own descriptor: one per call in flight.
        call->rtv = lentRtv_;
        call->rtv.ptr +=
            SIZE_T(statistics_.renderCalls % info_.maxCallsInFlight) * rtvDescriptorSize_;
        D3D12_RENDER_TARGET_VIEW_DESC view{};
        view.Format = format;
        view.ViewDimension = desc.SampleDesc.Count > 1 ? D3D12_RTV_DIMENSION_TEXTURE2DMS
                                                       : D3D12_RTV_DIMENSION_TEXTURE2D;
        device_->CreateRenderTargetView(output.target.resource, &view, call->rtv);
    }
    // The stages read the frame's switches (the render mask) like a compute pass.
    const core::PassPlan& plan = call->setup->plan;
    const core::SwitchValues values =
        core::PassSwitchValues(plan.features, *plan.Find(core::PassKind::Composite));
    const dxbc::DxbcShader* vertex = dxbc::FindDxbc("CompositeVertex", values.values);
    const dxbc::DxbcShader* pixel = dxbc::FindDxbc("CompositeFragment", values.values);
    if (vertex == nullptr || pixel == nullptr) {
        return Fail(Status::ParameterOutOfRange,
                    "the composite: no prebuilt DXBC of CompositeVertex and CompositeFragment for "
                    "render mask %d (Shaders/D3D/PrebuiltSwitches.txt)",
                    values[core::SwitchId::HBAO_RENDER_MASK]);
    }
    const D3D12_RENDER_TARGET_BLEND_DESC blend = ToBlendDesc(output.desc);
    for (const CachedCompositePipeline& p : compositePipelines_) {
        if (p.pixel == pixel->code && p.format == format && p.samples == desc.SampleDesc.Count &&
            SameBlend(p.blend, blend)) {
            call->compositePipeline = p.pipeline;
            return Success();
        }
    }
    Result r = CreateCompositePipeline(*vertex, *pixel, format, desc.SampleDesc.Count, blend,
                                       &call->compositePipeline);
    if (!r) return r;
    compositePipelines_.push_back(
        {pixel->code, format, desc.SampleDesc.Count, blend, call->compositePipeline});
    return Success();
}

Result ContextImpl::CreateCompositePipeline(const dxbc::DxbcShader& vertex,
                                            const dxbc::DxbcShader& pixel, DXGI_FORMAT format,
                                            uint32_t samples,
                                            const D3D12_RENDER_TARGET_BLEND_DESC& blend,
                                            ID3D12PipelineState** pipeline) {
    D3D12_GRAPHICS_PIPELINE_STATE_DESC desc{};
    desc.pRootSignature = rootSignature_;
    desc.VS = {vertex.code, vertex.size};
    desc.PS = {pixel.code, pixel.size};
    desc.BlendState.RenderTarget[0] = blend;
    desc.SampleMask = 0xffffffffu;
    desc.RasterizerState.FillMode = D3D12_FILL_MODE_SOLID;
    desc.RasterizerState.CullMode = D3D12_CULL_MODE_NONE;
    desc.RasterizerState.DepthClipEnable = TRUE;
    desc.DepthStencilState.DepthEnable = FALSE;
    desc.DepthStencilState.StencilEnable = FALSE;
    desc.PrimitiveTopologyType = D3D12_PRIMITIVE_TOPOLOGY_TYPE_TRIANGLE;
    desc.NumRenderTargets = 1;
    desc.RTVFormats[0] = format;
    desc.SampleDesc.Count = samples;
    desc.NodeMask = info_.nodeMask;
    const HRESULT hr = device_->CreateGraphicsPipelineState(&desc, IidOf<ID3D12PipelineState>(),
                                                            reinterpret_cast<void**>(pipeline));
    if (FAILED(hr)) return HrFail("CreateGraphicsPipelineState (the composite)", hr);
    ++statistics_.pipelinesCreated;
    return Success();
}

void ContextImpl::RecordComposite(ID3D12GraphicsCommandList* list, const CallResources& call,
                                  D3D12_GPU_DESCRIPTOR_HANDLE table) {
    const core::FrameSetup& setup = *call.setup;
    list->SetPipelineState(call.compositePipeline);
    list->SetGraphicsRootSignature(rootSignature_);
    list->SetGraphicsRootDescriptorTable(0, table);
    list->IASetPrimitiveTopology(D3D_PRIMITIVE_TOPOLOGY_TRIANGLELIST);
    const D3D12_VIEWPORT viewport{static_cast<float>(setup.viewportX),
                                  static_cast<float>(setup.viewportY),
                                  static_cast<float>(setup.width),
                                  static_cast<float>(setup.height),
                                  0.0f,
                                  1.0f};
    list->RSSetViewports(1, &viewport);
    const D3D12_RECT scissor{static_cast<LONG>(setup.viewportX), static_cast<LONG>(setup.viewportY),
                             static_cast<LONG>(setup.viewportX + setup.width),
                             static_cast<LONG>(setup.viewportY + setup.height)};
    list->RSSetScissorRects(1, &scissor);
    list->OMSetRenderTargets(1, &call.rtv, FALSE, nullptr);
    list->OMSetBlendFactor(call.output->desc.customBlend.constantColor);
    list->DrawInstanced(3, 1, 0, 0);
}

}  // namespace hbao::d3d12

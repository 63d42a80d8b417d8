// The D3D11 context's graphics composite, for what the compute passes cannot write: a custom
// blend state, a multisampled output (compute shader 5.0 has no multisampled UAVs) and an output
// the compute passes cannot store to (no unordered access, another format, or no typed UAV loads
// of it). A full-screen triangle into the application's render target view with the output's
// blend state; the shaders, the blend states and the fixed rasterizer and depth states are made
// once and kept.
#include "Core/ResultBuilder.h"
#include "Core/ShaderVariants.h"
#include "HBAOBindings.h"
#include "RHI/D3D11/D3D11ContextImpl.h"
#include "RHI/D3D11/D3D11Conversions.h"

namespace hbao::d3d11 {

using core::Fail;
using core::Success;

Result ContextImpl::PrepareComposite(CallResources* call) {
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
    HRESULT hr = S_OK;
    if (compositeVertex_ == nullptr) {
        hr = device_->CreateVertexShader(vertex->code, vertex->size, nullptr, &compositeVertex_);
        if (FAILED(hr)) return HrFail("CreateVertexShader (the composite)", hr);
        ++statistics_.pipelinesCreated;
        D3D11_RASTERIZER_DESC raster{};
        raster.FillMode = D3D11_FILL_SOLID;
        raster.CullMode = D3D11_CULL_NONE;
        raster.DepthClipEnable = TRUE;
        hr = device_->CreateRasterizerState(&raster, &compositeRasterizer_);
        if (FAILED(hr)) return HrFail("CreateRasterizerState (the composite)", hr);
        D3D11_DEPTH_STENCIL_DESC depth{};
        depth.DepthEnable = FALSE;
        depth.DepthWriteMask = D3D11_DEPTH_WRITE_MASK_ZERO;
        depth.DepthFunc = D3D11_COMPARISON_ALWAYS;
        depth.StencilEnable = FALSE;
        hr = device_->CreateDepthStencilState(&depth, &compositeDepth_);
        if (FAILED(hr)) return HrFail("CreateDepthStencilState (the composite)", hr);
    }
    call->compositePixel = nullptr;
    for (const CachedPixelShader& p : compositePixels_)
        if (p.code == pixel->code) call->compositePixel = p.shader;
    if (call->compositePixel == nullptr) {
        hr = device_->CreatePixelShader(pixel->code, pixel->size, nullptr, &call->compositePixel);
        if (FAILED(hr)) return HrFail("CreatePixelShader (the composite)", hr);
        ++statistics_.pipelinesCreated;
        compositePixels_.push_back({pixel->code, call->compositePixel});
    }
    const D3D11_RENDER_TARGET_BLEND_DESC blend = ToBlendDesc(call->output->desc);
    call->compositeBlend = nullptr;
    for (const CachedBlend& b : compositeBlends_)
        if (SameBlend(b.desc, blend)) call->compositeBlend = b.state;
    if (call->compositeBlend == nullptr) {
        D3D11_BLEND_DESC desc{};
        desc.RenderTarget[0] = blend;
        hr = device_->CreateBlendState(&desc, &call->compositeBlend);
        if (FAILED(hr)) return HrFail("CreateBlendState (the composite)", hr);
        compositeBlends_.push_back({blend, call->compositeBlend});
    }
    return Success();
}

void ContextImpl::RunComposite(ID3D11DeviceContext* context, const CallResources& call) {
    const core::FrameSetup& setup = *call.setup;
    const core::PassPlan& plan = setup.plan;
    // The AO it draws: BlurY's result, or ReinterleaveAO's without a blur (the core's table).
    const core::PassBindingList bindings =
        core::ResolveBindings(plan, call.targets->layout, *plan.Find(core::PassKind::Composite),
                              call.input->secondDepthTexture.shaderResourceView != nullptr);
    ID3D11ShaderResourceView* finalAO = nullptr;
    for (uint32_t i = 0; i < bindings.count; ++i) {
        const core::PassBinding& b = bindings.bindings[i];
        if (b.slot == HBAO_SLOT_FINAL_AO && b.resource == core::Resource::Target)
            finalAO = call.targets->set.Find(b.target)->shaderResourceView;
    }
    context->IASetInputLayout(nullptr);
    context->IASetPrimitiveTopology(D3D11_PRIMITIVE_TOPOLOGY_TRIANGLELIST);
    context->VSSetShader(compositeVertex_, nullptr, 0);
    context->HSSetShader(nullptr, nullptr, 0);
    context->DSSetShader(nullptr, nullptr, 0);
    context->GSSetShader(nullptr, nullptr, 0);
    context->PSSetShader(call.compositePixel, nullptr, 0);
    context->PSSetConstantBuffers(0, 1, &constants_);
    context->PSSetShaderResources(HBAO_SLOT_FINAL_AO, 1, &finalAO);
    context->PSSetSamplers(HBAO_SLOT_FINAL_AO, 1, &sampler_);
    const D3D11_VIEWPORT viewport{static_cast<float>(setup.viewportX),
                                  static_cast<float>(setup.viewportY),
                                  static_cast<float>(setup.width),
                                  static_cast<float>(setup.height),
                                  0.0f,
                                  1.0f};
    context->RSSetViewports(1, &viewport);
    context->RSSetState(compositeRasterizer_);
    context->OMSetDepthStencilState(compositeDepth_, 0);
    context->OMSetBlendState(call.compositeBlend, call.output->desc.customBlend.constantColor,
                             0xffffffffu);
    ID3D11RenderTargetView* rtv = call.output->target.renderTargetView;
    context->OMSetRenderTargets(1, &rtv, nullptr);
    context->Draw(3, 0);
    ID3D11ShaderResourceView* none = nullptr;
    context->PSSetShaderResources(HBAO_SLOT_FINAL_AO, 1, &none);
    context->OMSetRenderTargets(0, nullptr, nullptr);
}

}  // namespace hbao::d3d11

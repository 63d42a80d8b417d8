// RenderAO on D3D11: the arguments are checked against what their views and resources say; the
// core validates the frame and plans it; everything the plan needs is made before the first
// command, so a failure runs nothing; then, with the application's state saved, each pass binds
// the core's slots at their D3D registers (HBAOBindings.h) and dispatches, and everything it
// bound is unbound again, so that a target written by one pass is never still bound for writing
// when the next reads it.
#include <cstring>

#include "Core/FrameConstants.h"
#include "Core/ResultBuilder.h"
#include "HBAOShared.h"
#include "RHI/D3D11/D3D11ContextImpl.h"
#include "RHI/D3D11/D3D11Conversions.h"
#include "RHI/D3D11/D3D11StateGuard.h"

namespace hbao::d3d11 {

using core::Fail;
using core::PassKind;
using core::Success;

namespace {

// The 2D texture a view is of, without a reference of the caller's; null otherwise.
ID3D11Texture2D* TextureOf(ID3D11View* view, ID3D11Resource** resource) {
    view->GetResource(resource);
    ID3D11Texture2D* texture = nullptr;
    if (FAILED((*resource)->QueryInterface(IidOf<ID3D11Texture2D>(),
                                           reinterpret_cast<void**>(&texture)))) {
        texture = nullptr;
    }
    // The view holds the resource: the context needs no reference of its own during the call.
    (*resource)->Release();
    if (texture != nullptr) texture->Release();
    return texture;
}

}  // namespace

Result ContextImpl::RenderAO(ID3D11DeviceContext* deviceContext, const InputData& input,
                             const Parameters& parameters, const OutputData& output) {
    CallResources call;
    Result r = CheckArguments(deviceContext, input, output, &call);
    if (!r) return r;
    core::FrameSetup setup;
    r = core::PrepareFrame(ToFrameDesc(input, output, Capabilities(!call.composite)), parameters,
                           &setup);
    if (!r) return r;
    const core::PassPlan& plan = setup.plan;
    call.setup = &setup;
    call.input = &input;
    call.output = &output;
    call.composite = plan.Contains(PassKind::Composite);
    if (call.composite) {
        r = PrepareComposite(&call);
        if (!r) return r;
    } else {
        r = PrepareOutputView(&call);
        if (!r) return r;
    }
    r = FindOrCreateTargets(core::BuildTargetLayout(plan), plan.tileCount, &call.targets);
    if (!r) return r;
    r = PrepareShaders(call);
    if (!r) return r;
    D3D11_MAPPED_SUBRESOURCE mapped{};
    const HRESULT hr = deviceContext->Map(constants_, 0, D3D11_MAP_WRITE_DISCARD, 0, &mapped);
    if (FAILED(hr)) return HrFail("ID3D11DeviceContext::Map (the constants)", hr);
    core::BuildFrameConstants(setup, output.desc,
                              reinterpret_cast<shader::HBAOFrameConstants*>(mapped.pData));
    deviceContext->Unmap(constants_, 0);

    call.call = statistics_.renderCalls++;
    // Timestamps and the coverage counts are read back through the immediate context, which
    // cannot tell whether a deferred context's command list has run yet: only calls on the
    // immediate context take them (a deferred call's GetCallTimings and GetCallCoverage stay not
    // valid).
    const bool immediate = deviceContext->GetType() == D3D11_DEVICE_CONTEXT_IMMEDIATE;
    if (immediate) coverage_.Begin(call.call, setup);
    targets_.CollectRetired(statistics_.renderCalls,
                            [this](TargetSet& set) { DestroyTargets(set); });
    targets_.MarkUsed(call.targets, call.call);

    const StateGuard guard(deviceContext);
    ID3D11Query* disjoint = nullptr;
    const bool stamps = immediate && timestamps_.Enabled();
    if (stamps) {
        disjoint = disjoint_[call.call % info_.maxCallsInFlight];
        deviceContext->Begin(disjoint);
        Timestamp(deviceContext, timestamps_.Begin(call.call));
    }
    TargetSet& targets = call.targets->set;
    if (targets.tiles != nullptr) deviceContext->CopyResource(targets.tiles, targets.tileReset);
    for (uint32_t i = 0; i < plan.count; ++i) {
        RunPass(deviceContext, call, i);
        if (stamps) Timestamp(deviceContext, timestamps_.AfterPass(call.call, plan.passes[i].kind));
    }
    uint32_t firstWord = 0;
    if (immediate && targets.tiles != nullptr && coverage_.Find(call.call, &firstWord)) {
        const UINT first = 2 * targets.tileCount * sizeof(uint32_t);
        const D3D11_BOX counters{first, 0, 0, first + core::CoverageRing::kWords * 4, 1, 1};
        deviceContext->CopySubresourceRegion(
            coverageStaging_[firstWord / core::CoverageRing::kWords], 0, 0, 0, 0, targets.tiles, 0,
            &counters);
    }
    if (disjoint != nullptr) deviceContext->End(disjoint);
    return Success();
}

void ContextImpl::Timestamp(ID3D11DeviceContext* context, uint32_t query) {
    context->End(stamps_[query]);
}

Result ContextImpl::CheckView(ID3D11View* view, const TextureInfo& info, const char* field,
                              Status sizeStatus, Status samplesStatus, ViewFacts* facts) const {
    ID3D11Texture2D* texture = TextureOf(view, &facts->resource);
    if (texture == nullptr) {
        return Fail(Status::UnsupportedTextureFormat, "%s is not a view of a 2D texture", field);
    }
    texture->GetDesc(&facts->desc);
    const D3D11_TEXTURE2D_DESC& d = facts->desc;
    if (d.Width < info.width || d.Height < info.height) {
        return Fail(sizeStatus, "%s's info says %ux%u, but the texture is %ux%u", field, info.width,
                    info.height, d.Width, d.Height);
    }
    if (d.SampleDesc.Count != info.sampleCount) {
        return Fail(samplesStatus, "%s's info says %u sample(s), but the texture has %u", field,
                    info.sampleCount, d.SampleDesc.Count);
    }
    return Success();
}

bool ContextImpl::ComputeWritesOutput(const ViewFacts& output, DXGI_FORMAT viewFormat) const {
    const int index = dxgi::OutputFormatIndex(output.desc.Format);
    // The compute passes write through a UAV of the UNORM or FLOAT format, so only where the
    // render target view has that format too: an sRGB view would have the draw encode the
    // colour, which a UAV store does not.
    return index >= 0 && typedUavLoads_[index] && output.desc.SampleDesc.Count == 1 &&
           (output.desc.BindFlags & D3D11_BIND_UNORDERED_ACCESS) != 0 &&
           viewFormat == dxgi::OutputUavFormat(index);
}

Result ContextImpl::CheckArguments(ID3D11DeviceContext* deviceContext, const InputData& input,
                                   const OutputData& output, CallResources* call) const {
    if (deviceContext == nullptr) return Fail(Status::NullArgument, "deviceContext is null");
    if (input.depthTexture.shaderResourceView == nullptr)
        return Fail(Status::NullArgument, "input.depthTexture.shaderResourceView is null");
    if (input.normals.enable && input.normalTexture.shaderResourceView == nullptr) {
        return Fail(Status::NullArgument,
                    "input.normalTexture.shaderResourceView is null, but input.normals.enable "
                    "is set");
    }
    if (output.target.renderTargetView == nullptr)
        return Fail(Status::NullArgument, "output.target.renderTargetView is null");
    const Texture* inputs[] = {&input.depthTexture, &input.secondDepthTexture,
                               &input.normalTexture};
    const char* names[] = {"input.depthTexture.shaderResourceView",
                           "input.secondDepthTexture.shaderResourceView",
                           "input.normalTexture.shaderResourceView"};
    const Status sizes[] = {Status::InvalidDepthTextureResolution,
                            Status::InvalidSecondDepthTextureResolution,
                            Status::InvalidNormalTextureResolution};
    const Status samples[] = {Status::InvalidDepthTextureSampleCount,
                              Status::InvalidSecondDepthTextureSampleCount,
                              Status::InvalidNormalTextureSampleCount};
    ViewFacts* facts[] = {&call->depth, &call->secondDepth, &call->normals};
    for (int i = 0; i < 3; ++i) {
        ID3D11ShaderResourceView* view = inputs[i]->shaderResourceView;
        if (view == nullptr || (i == 2 && !input.normals.enable)) continue;
        D3D11_SHADER_RESOURCE_VIEW_DESC desc{};
        view->GetDesc(&desc);
        const bool multisampled = inputs[i]->info.sampleCount > 1;
        const D3D11_SRV_DIMENSION expected =
            multisampled ? D3D11_SRV_DIMENSION_TEXTURE2DMS : D3D11_SRV_DIMENSION_TEXTURE2D;
        if (desc.ViewDimension != expected) {
            return Fail(Status::UnsupportedTextureFormat,
                        "%s has D3D11_SRV_DIMENSION %d; the shaders read a %s view", names[i],
                        static_cast<int>(desc.ViewDimension),
                        multisampled ? "TEXTURE2DMS" : "TEXTURE2D");
        }
        if (!dxgi::IsFloatReadableView(desc.Format)) {
            return Fail(Status::UnsupportedTextureFormat,
                        "%s has DXGI_FORMAT %d, which the shaders cannot read as float (a depth "
                        "buffer is viewed as R32_FLOAT, R24_UNORM_X8_TYPELESS, R16_UNORM or "
                        "R32_FLOAT_X8X24_TYPELESS)",
                        names[i], static_cast<int>(desc.Format));
        }
        Result r = CheckView(view, inputs[i]->info, names[i], sizes[i], samples[i], facts[i]);
        if (!r) return r;
    }
    // The compute passes write the texture's first mip through a view of their own: the render
    // target view must name that.
    D3D11_RENDER_TARGET_VIEW_DESC rtv{};
    output.target.renderTargetView->GetDesc(&rtv);
    const bool firstMip =
        rtv.ViewDimension == D3D11_RTV_DIMENSION_TEXTURE2DMS ||
        (rtv.ViewDimension == D3D11_RTV_DIMENSION_TEXTURE2D && rtv.Texture2D.MipSlice == 0);
    if (!firstMip) {
        return Fail(
            Status::UnsupportedTextureFormat,
            "output.target.renderTargetView has D3D11_RTV_DIMENSION %d (mip %u): a view "
            "of a 2D texture's first mip is needed",
            static_cast<int>(rtv.ViewDimension),
            rtv.ViewDimension == D3D11_RTV_DIMENSION_TEXTURE2D ? rtv.Texture2D.MipSlice : 0u);
    }
    Result r = CheckView(output.target.renderTargetView, output.target.info,
                         "output.target.renderTargetView", Status::InvalidOutputTextureResolution,
                         Status::InvalidOutputTextureSampleCount, &call->target);
    if (!r) return r;
    for (int i = 0; i < 3; ++i) {
        if (facts[i]->resource != nullptr && facts[i]->resource == call->target.resource) {
            return Fail(Status::OutputAliasesInput,
                        "output.target.renderTargetView is of the texture of %s: the call would "
                        "write a texture it reads",
                        names[i]);
        }
    }
    call->composite = !ComputeWritesOutput(call->target, rtv.Format);
    return Success();
}

Result ContextImpl::PrepareOutputView(CallResources* call) {
    ID3D11Resource* resource = call->target.resource;
    if (outputView_.resource != resource) {
        ReleaseComObject(outputView_.view);
        ReleaseComObject(outputView_.resource);
        D3D11_UNORDERED_ACCESS_VIEW_DESC view{};
        view.Format = dxgi::OutputUavFormat(dxgi::OutputFormatIndex(call->target.desc.Format));
        view.ViewDimension = D3D11_UAV_DIMENSION_TEXTURE2D;
        const HRESULT hr = device_->CreateUnorderedAccessView(resource, &view, &outputView_.view);
        if (FAILED(hr)) return HrFail("CreateUnorderedAccessView (the output)", hr);
        outputView_.resource = resource;
        resource->AddRef();
    }
    call->outputView = outputView_.view;
    return Success();
}

// Binds the pass's slots at their registers: shader resources t<slot>, the constants b0, every
// sampler slot the one point sampler, storage u<register>. A slot the pass declares but does not
// use this frame gets a null view, which D3D11 reads as zeros.
void ContextImpl::BindPass(ID3D11DeviceContext* context, const CallResources& call,
                           uint32_t index) {
    const core::PassPlan& plan = call.setup->plan;
    const core::PlannedPass& pass = plan.passes[index];
    TargetSet& targets = call.targets->set;
    const core::PassBindingList bindings =
        core::ResolveBindings(plan, call.targets->layout, pass,
                              call.input->secondDepthTexture.shaderResourceView != nullptr);
    ID3D11ShaderResourceView* views[StateGuard::kResourceSlots] = {};
    ID3D11UnorderedAccessView* uavs[StateGuard::kUavSlots] = {};
    for (uint32_t i = 0; i < bindings.count; ++i) {
        const core::PassBinding& b = bindings.bindings[i];
        const core::SlotInfo& slot = core::Slot(b.slot);
        const uint32_t reg = core::D3DRegister(slot);
        const bool read = slot.access == core::SlotAccess::Sampled;
        switch (b.resource) {
            case core::Resource::Constants:
            case core::Resource::StandIn:
                break;
            case core::Resource::InputDepth:
                views[reg] = call.input->depthTexture.shaderResourceView;
                break;
            case core::Resource::InputSecondDepth:
                views[reg] = call.input->secondDepthTexture.shaderResourceView;
                break;
            case core::Resource::InputNormals:
                views[reg] = call.input->normalTexture.shaderResourceView;
                break;
            case core::Resource::Target: {
                TargetTexture* t = targets.Find(b.target);
                if (read) {
                    views[reg] = t->shaderResourceView;
                } else {
                    uavs[reg] = t->unorderedAccessView;
                }
                break;
            }
            case core::Resource::Output:
                // With the composite, the compute passes declare the output but never store to it.
                if (!call.composite) uavs[reg] = call.outputView;
                break;
            case core::Resource::Tiles:
                uavs[reg] = targets.tilesView;
                break;
        }
    }
    context->CSSetShaderResources(0, StateGuard::kResourceSlots, views);
    context->CSSetUnorderedAccessViews(0, StateGuard::kUavSlots, uavs, nullptr);
}

void ContextImpl::RunPass(ID3D11DeviceContext* context, const CallResources& call, uint32_t index) {
    const core::PlannedPass& pass = call.setup->plan.passes[index];
    if (pass.kind == PassKind::Composite) {
        RunComposite(context, call);
        return;
    }
    context->CSSetShader(call.shaders[index], nullptr, 0);
    context->CSSetConstantBuffers(0, 1, &constants_);
    ID3D11SamplerState* samplers[StateGuard::kResourceSlots];
    for (ID3D11SamplerState*& s : samplers)
        s = sampler_;
    context->CSSetSamplers(0, StateGuard::kResourceSlots, samplers);
    BindPass(context, call, index);
    context->Dispatch(pass.groups[0], pass.groups[1], pass.groups[2]);
    ID3D11ShaderResourceView* noViews[StateGuard::kResourceSlots] = {};
    ID3D11UnorderedAccessView* noUavs[StateGuard::kUavSlots] = {};
    context->CSSetShaderResources(0, StateGuard::kResourceSlots, noViews);
    context->CSSetUnorderedAccessViews(0, StateGuard::kUavSlots, noUavs, nullptr);
}

}  // namespace hbao::d3d11

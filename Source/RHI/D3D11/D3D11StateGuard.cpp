#include "RHI/D3D11/D3D11StateGuard.h"

namespace hbao::d3d11 {
namespace {

template <typename T>
void Drop(T*& object) {
    if (object != nullptr) object->Release();
    object = nullptr;
}

template <typename T, size_t N>
void Drop(T* (&objects)[N]) {
    for (T*& object : objects)
        Drop(object);
}

}  // namespace

StateGuard::StateGuard(ID3D11DeviceContext* context) : context_(context) {
    ID3D11DeviceContext* c = context_;
    c->CSGetShader(&computeShader_, nullptr, nullptr);
    c->CSGetConstantBuffers(0, 1, &compute_.constants);
    c->CSGetShaderResources(0, kResourceSlots, compute_.views);
    c->CSGetSamplers(0, kResourceSlots, compute_.samplers);
    c->CSGetUnorderedAccessViews(0, kUavSlots, computeUavs_);
    c->PSGetShader(&pixelShader_, nullptr, nullptr);
    c->PSGetConstantBuffers(0, 1, &pixel_.constants);
    c->PSGetShaderResources(0, kResourceSlots, pixel_.views);
    c->PSGetSamplers(0, kResourceSlots, pixel_.samplers);
    c->VSGetShader(&vertexShader_, nullptr, nullptr);
    c->HSGetShader(&hullShader_, nullptr, nullptr);
    c->DSGetShader(&domainShader_, nullptr, nullptr);
    c->GSGetShader(&geometryShader_, nullptr, nullptr);
    c->OMGetRenderTargetsAndUnorderedAccessViews(D3D11_SIMULTANEOUS_RENDER_TARGET_COUNT,
                                                 renderTargets_, &depthStencil_, 0, kUavSlots,
                                                 pixelUavs_);
    c->OMGetBlendState(&blend_, blendFactor_, &sampleMask_);
    c->OMGetDepthStencilState(&depthStencilState_, &stencilRef_);
    c->RSGetState(&rasterizer_);
    viewportCount_ = D3D11_VIEWPORT_AND_SCISSORRECT_OBJECT_COUNT_PER_PIPELINE;
    c->RSGetViewports(&viewportCount_, viewports_);
    scissorCount_ = D3D11_VIEWPORT_AND_SCISSORRECT_OBJECT_COUNT_PER_PIPELINE;
    c->RSGetScissorRects(&scissorCount_, scissors_);
    c->IAGetInputLayout(&inputLayout_);
    c->IAGetPrimitiveTopology(&topology_);
    c->GetPredication(&predicate_, &predicateValue_);
    // The passes run unpredicated, and with no render target, depth-stencil view or UAV of the
    // application's bound to the output merger: D3D11 would unbind (read as zero) a depth buffer
    // the compute passes read while it is still bound as a writable depth-stencil view.
    c->SetPredication(nullptr, FALSE);
    c->OMSetRenderTargetsAndUnorderedAccessViews(0, nullptr, nullptr, 0, 0, nullptr, nullptr);
}

StateGuard::~StateGuard() {
    Restore();
}

void StateGuard::Restore() {
    ID3D11DeviceContext* c = context_;
    // The library's views first unbound, so that restoring a view of the application's never
    // meets one of its resources still bound for writing (which D3D11 would refuse by unbinding).
    ID3D11UnorderedAccessView* noUavs[kUavSlots] = {};
    c->CSSetUnorderedAccessViews(0, kUavSlots, noUavs, nullptr);
    c->OMSetRenderTargetsAndUnorderedAccessViews(0, nullptr, nullptr, 0, 0, nullptr, nullptr);
    c->CSSetShader(computeShader_, nullptr, 0);
    c->CSSetConstantBuffers(0, 1, &compute_.constants);
    c->CSSetShaderResources(0, kResourceSlots, compute_.views);
    c->CSSetSamplers(0, kResourceSlots, compute_.samplers);
    // Counts of -1 keep the views' hidden counters as they were.
    UINT keepCounters[kUavSlots];
    for (UINT& count : keepCounters)
        count = ~0u;
    c->CSSetUnorderedAccessViews(0, kUavSlots, computeUavs_, keepCounters);
    c->PSSetShader(pixelShader_, nullptr, 0);
    c->PSSetConstantBuffers(0, 1, &pixel_.constants);
    c->PSSetShaderResources(0, kResourceSlots, pixel_.views);
    c->PSSetSamplers(0, kResourceSlots, pixel_.samplers);
    c->VSSetShader(vertexShader_, nullptr, 0);
    c->HSSetShader(hullShader_, nullptr, 0);
    c->DSSetShader(domainShader_, nullptr, 0);
    c->GSSetShader(geometryShader_, nullptr, 0);
    // The render targets up to the last one bound, then the UAVs from the first one bound after
    // them (D3D11 places the UAV slots after the render targets').
    UINT targets = 0, firstUav = kUavSlots;
    for (UINT i = 0; i < D3D11_SIMULTANEOUS_RENDER_TARGET_COUNT; ++i)
        if (renderTargets_[i] != nullptr) targets = i + 1;
    for (UINT i = kUavSlots; i-- > targets;)
        if (pixelUavs_[i] != nullptr) firstUav = i;
    if (firstUav == kUavSlots) {
        c->OMSetRenderTargets(targets, renderTargets_, depthStencil_);
    } else {
        c->OMSetRenderTargetsAndUnorderedAccessViews(targets, renderTargets_, depthStencil_,
                                                     firstUav, kUavSlots - firstUav,
                                                     pixelUavs_ + firstUav, keepCounters);
    }
    c->OMSetBlendState(blend_, blendFactor_, sampleMask_);
    c->OMSetDepthStencilState(depthStencilState_, stencilRef_);
    c->RSSetState(rasterizer_);
    c->RSSetViewports(viewportCount_, viewports_);
    c->RSSetScissorRects(scissorCount_, scissors_);
    c->IASetInputLayout(inputLayout_);
    c->IASetPrimitiveTopology(topology_);
    c->SetPredication(predicate_, predicateValue_);

    Drop(computeShader_);
    Drop(compute_.constants);
    Drop(compute_.views);
    Drop(compute_.samplers);
    Drop(computeUavs_);
    Drop(pixelShader_);
    Drop(pixel_.constants);
    Drop(pixel_.views);
    Drop(pixel_.samplers);
    Drop(vertexShader_);
    Drop(hullShader_);
    Drop(domainShader_);
    Drop(geometryShader_);
    Drop(renderTargets_);
    Drop(depthStencil_);
    Drop(pixelUavs_);
    Drop(blend_);
    Drop(depthStencilState_);
    Drop(rasterizer_);
    Drop(inputLayout_);
    Drop(predicate_);
}

}  // namespace hbao::d3d11

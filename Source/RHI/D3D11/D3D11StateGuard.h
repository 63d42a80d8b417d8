// The device context state RenderAO touches, saved on entry and set back before it returns: D3D11
// has no command list of the context's own, so the application's bindings must survive the call.
// Every interface a Get* method returns holds a reference until the restore releases it.
#pragma once

#include "RHI/D3D11/D3D11Api.h"

namespace hbao::d3d11 {

class StateGuard {
public:
    // The slots saved per stage: the library binds shader resources and samplers t0-t15 / s0-s15
    // at most (HBAOBindings.h), one constant buffer (b0) and the compute UAVs u0-u7.
    static constexpr UINT kResourceSlots = 16;
    static constexpr UINT kUavSlots = D3D11_PS_CS_UAV_REGISTER_COUNT;

    explicit StateGuard(ID3D11DeviceContext* context);
    ~StateGuard();
    StateGuard(const StateGuard&) = delete;
    StateGuard& operator=(const StateGuard&) = delete;

private:
    struct Stage {
        ID3D11Buffer* constants = nullptr;
        ID3D11ShaderResourceView* views[kResourceSlots] = {};
        ID3D11SamplerState* samplers[kResourceSlots] = {};
    };
    void Restore();

    ID3D11DeviceContext* context_;
    ID3D11ComputeShader* computeShader_ = nullptr;
    Stage compute_;
    ID3D11UnorderedAccessView* computeUavs_[kUavSlots] = {};
    ID3D11PixelShader* pixelShader_ = nullptr;
    Stage pixel_;
    ID3D11VertexShader* vertexShader_ = nullptr;
    ID3D11HullShader* hullShader_ = nullptr;
    ID3D11DomainShader* domainShader_ = nullptr;
    ID3D11GeometryShader* geometryShader_ = nullptr;
    ID3D11RenderTargetView* renderTargets_[D3D11_SIMULTANEOUS_RENDER_TARGET_COUNT] = {};
    ID3D11DepthStencilView* depthStencil_ = nullptr;
    // The output merger's UAVs (pixel shaders'), in the slots after the render targets.
    ID3D11UnorderedAccessView* pixelUavs_[D3D11_PS_CS_UAV_REGISTER_COUNT] = {};
    ID3D11BlendState* blend_ = nullptr;
    FLOAT blendFactor_[4] = {};
    UINT sampleMask_ = 0;
    ID3D11DepthStencilState* depthStencilState_ = nullptr;
    UINT stencilRef_ = 0;
    ID3D11RasterizerState* rasterizer_ = nullptr;
    D3D11_VIEWPORT viewports_[D3D11_VIEWPORT_AND_SCISSORRECT_OBJECT_COUNT_PER_PIPELINE] = {};
    UINT viewportCount_ = 0;
    D3D11_RECT scissors_[D3D11_VIEWPORT_AND_SCISSORRECT_OBJECT_COUNT_PER_PIPELINE] = {};
    UINT scissorCount_ = 0;
    ID3D11InputLayout* inputLayout_ = nullptr;
    D3D11_PRIMITIVE_TOPOLOGY topology_ = D3D11_PRIMITIVE_TOPOLOGY_UNDEFINED;
    ID3D11Predicate* predicate_ = nullptr;
    BOOL predicateValue_ = FALSE;
};

}  // namespace hbao::d3d11

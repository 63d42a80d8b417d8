#include "RHI/D3D11/D3D11Conversions.h"

#include "Core/ResultBuilder.h"

namespace hbao::d3d11 {

Result HrFail(const char* call, HRESULT result) {
    return core::Fail(Status::D3DCallFailed, "%s returned HRESULT 0x%08x", call,
                      static_cast<unsigned>(result));
}

namespace {

D3D11_BLEND ToD3D(BlendFactor f, bool alpha) {
    switch (f) {
        case BlendFactor::Zero:
            return D3D11_BLEND_ZERO;
        case BlendFactor::One:
            return D3D11_BLEND_ONE;
        // D3D forbids colour factors for alpha; on the alpha channel a colour factor is the
        // alpha factor in every API.
        case BlendFactor::SrcColor:
            return alpha ? D3D11_BLEND_SRC_ALPHA : D3D11_BLEND_SRC_COLOR;
        case BlendFactor::OneMinusSrcColor:
            return alpha ? D3D11_BLEND_INV_SRC_ALPHA : D3D11_BLEND_INV_SRC_COLOR;
        case BlendFactor::SrcAlpha:
            return D3D11_BLEND_SRC_ALPHA;
        case BlendFactor::OneMinusSrcAlpha:
            return D3D11_BLEND_INV_SRC_ALPHA;
        case BlendFactor::DstColor:
            return alpha ? D3D11_BLEND_DEST_ALPHA : D3D11_BLEND_DEST_COLOR;
        case BlendFactor::OneMinusDstColor:
            return alpha ? D3D11_BLEND_INV_DEST_ALPHA : D3D11_BLEND_INV_DEST_COLOR;
        case BlendFactor::DstAlpha:
            return D3D11_BLEND_DEST_ALPHA;
        case BlendFactor::OneMinusDstAlpha:
            return D3D11_BLEND_INV_DEST_ALPHA;
        case BlendFactor::ConstantColor:
            return D3D11_BLEND_BLEND_FACTOR;
        case BlendFactor::OneMinusConstantColor:
            return D3D11_BLEND_INV_BLEND_FACTOR;
    }
    return D3D11_BLEND_ZERO;
}

D3D11_BLEND_OP ToD3D(BlendOp op) {
    switch (op) {
        case BlendOp::Add:
            return D3D11_BLEND_OP_ADD;
        case BlendOp::Subtract:
            return D3D11_BLEND_OP_SUBTRACT;
        case BlendOp::ReverseSubtract:
            return D3D11_BLEND_OP_REV_SUBTRACT;
        case BlendOp::Min:
            return D3D11_BLEND_OP_MIN;
        case BlendOp::Max:
            return D3D11_BLEND_OP_MAX;
    }
    return D3D11_BLEND_OP_ADD;
}

}  // namespace

D3D11_RENDER_TARGET_BLEND_DESC ToBlendDesc(const OutputDesc& output) {
    D3D11_RENDER_TARGET_BLEND_DESC b{};
    b.SrcBlend = b.SrcBlendAlpha = D3D11_BLEND_ONE;
    b.DestBlend = b.DestBlendAlpha = D3D11_BLEND_ZERO;
    b.BlendOp = b.BlendOpAlpha = D3D11_BLEND_OP_ADD;
    constexpr UINT8 kRgb = D3D11_COLOR_WRITE_ENABLE_RED | D3D11_COLOR_WRITE_ENABLE_GREEN |
                           D3D11_COLOR_WRITE_ENABLE_BLUE;
    const bool debugView = output.renderMask != RenderMask::AmbientOcclusion;
    if (debugView || output.blendMode == BlendMode::OverwriteRGB) {
        b.RenderTargetWriteMask = kRgb;
    } else if (output.blendMode == BlendMode::MultiplyRGB) {
        b.BlendEnable = TRUE;
        b.SrcBlend = D3D11_BLEND_DEST_COLOR;
        b.DestBlend = D3D11_BLEND_ZERO;
        b.SrcBlendAlpha = D3D11_BLEND_ZERO;
        b.DestBlendAlpha = D3D11_BLEND_ONE;
        b.RenderTargetWriteMask = kRgb;
    } else {
        const CustomBlendState& c = output.customBlend;
        b.BlendEnable = c.blendEnable ? TRUE : FALSE;
        b.SrcBlend = ToD3D(c.srcColorFactor, false);
        b.DestBlend = ToD3D(c.dstColorFactor, false);
        b.BlendOp = ToD3D(c.colorOp);
        b.SrcBlendAlpha = ToD3D(c.srcAlphaFactor, true);
        b.DestBlendAlpha = ToD3D(c.dstAlphaFactor, true);
        b.BlendOpAlpha = ToD3D(c.alphaOp);
        b.RenderTargetWriteMask = static_cast<UINT8>(c.writeMask & 0xF);  // R, G, B, A as in D3D
    }
    return b;
}

bool SameBlend(const D3D11_RENDER_TARGET_BLEND_DESC& a, const D3D11_RENDER_TARGET_BLEND_DESC& b) {
    return a.BlendEnable == b.BlendEnable && a.SrcBlend == b.SrcBlend &&
           a.DestBlend == b.DestBlend && a.BlendOp == b.BlendOp &&
           a.SrcBlendAlpha == b.SrcBlendAlpha && a.DestBlendAlpha == b.DestBlendAlpha &&
           a.BlendOpAlpha == b.BlendOpAlpha && a.RenderTargetWriteMask == b.RenderTargetWriteMask;
}

core::FrameDesc ToFrameDesc(const InputData& input, const OutputData& output,
                            const core::FrameDesc& backend) {
    core::FrameDesc frame = backend;
    frame.depth = input.depth;
    frame.depthTexture = input.depthTexture.info;
    frame.hasSecondDepth = input.secondDepthTexture.shaderResourceView != nullptr;
    frame.secondDepthTexture = input.secondDepthTexture.info;
    frame.normals = input.normals;
    frame.normalTexture = input.normalTexture.info;
    frame.output = output.desc;
    frame.outputTexture = output.target.info;
    return frame;
}

}  // namespace hbao::d3d11

#include "RHI/D3D12/D3D12Conversions.h"

#include "Core/ResultBuilder.h"

namespace hbao::d3d12 {

Result HrFail(const char* call, HRESULT result) {
    return core::Fail(Status::D3DCallFailed, "%s returned HRESULT 0x%08x", call,
                      static_cast<unsigned>(result));
}

namespace {

// The headers' operator| on the state enum is not constexpr: the bits are summed as integers.
constexpr uint32_t kReadStates =
    uint32_t{D3D12_RESOURCE_STATE_VERTEX_AND_CONSTANT_BUFFER} + D3D12_RESOURCE_STATE_INDEX_BUFFER +
    D3D12_RESOURCE_STATE_DEPTH_READ + D3D12_RESOURCE_STATE_NON_PIXEL_SHADER_RESOURCE +
    D3D12_RESOURCE_STATE_PIXEL_SHADER_RESOURCE + D3D12_RESOURCE_STATE_INDIRECT_ARGUMENT +
    D3D12_RESOURCE_STATE_COPY_SOURCE + D3D12_RESOURCE_STATE_RESOLVE_SOURCE;
constexpr uint32_t kWriteStates[] = {
    D3D12_RESOURCE_STATE_RENDER_TARGET, D3D12_RESOURCE_STATE_UNORDERED_ACCESS,
    D3D12_RESOURCE_STATE_DEPTH_WRITE,   D3D12_RESOURCE_STATE_STREAM_OUT,
    D3D12_RESOURCE_STATE_COPY_DEST,     D3D12_RESOURCE_STATE_RESOLVE_DEST};

}  // namespace

bool IsValidResourceState(uint32_t state) {
    if ((state & ~kReadStates) == 0) return true;
    for (uint32_t write : kWriteStates)
        if (state == write) return true;
    return false;
}

namespace {

D3D12_BLEND ToD3D(BlendFactor f, bool alpha) {
    switch (f) {
        case BlendFactor::Zero:
            return D3D12_BLEND_ZERO;
        case BlendFactor::One:
            return D3D12_BLEND_ONE;
        // D3D forbids colour factors for alpha; on the alpha channel a colour factor is the
        // alpha factor in every API.
        case BlendFactor::SrcColor:
            return alpha ? D3D12_BLEND_SRC_ALPHA : D3D12_BLEND_SRC_COLOR;
        case BlendFactor::OneMinusSrcColor:
            return alpha ? D3D12_BLEND_INV_SRC_ALPHA : D3D12_BLEND_INV_SRC_COLOR;
        case BlendFactor::SrcAlpha:
            return D3D12_BLEND_SRC_ALPHA;
        case BlendFactor::OneMinusSrcAlpha:
            return D3D12_BLEND_INV_SRC_ALPHA;
        case BlendFactor::DstColor:
            return alpha ? D3D12_BLEND_DEST_ALPHA : D3D12_BLEND_DEST_COLOR;
        case BlendFactor::OneMinusDstColor:
            return alpha ? D3D12_BLEND_INV_DEST_ALPHA : D3D12_BLEND_INV_DEST_COLOR;
        case BlendFactor::DstAlpha:
            return D3D12_BLEND_DEST_ALPHA;
        case BlendFactor::OneMinusDstAlpha:
            return D3D12_BLEND_INV_DEST_ALPHA;
        case BlendFactor::ConstantColor:
            return D3D12_BLEND_BLEND_FACTOR;
        case BlendFactor::OneMinusConstantColor:
            return D3D12_BLEND_INV_BLEND_FACTOR;
    }
    return D3D12_BLEND_ZERO;
}

D3D12_BLEND_OP ToD3D(BlendOp op) {
    switch (op) {
        case BlendOp::Add:
            return D3D12_BLEND_OP_ADD;
        case BlendOp::Subtract:
            return D3D12_BLEND_OP_SUBTRACT;
        case BlendOp::ReverseSubtract:
            return D3D12_BLEND_OP_REV_SUBTRACT;
        case BlendOp::Min:
            return D3D12_BLEND_OP_MIN;
        case BlendOp::Max:
            return D3D12_BLEND_OP_MAX;
    }
    return D3D12_BLEND_OP_ADD;
}

}  // namespace

D3D12_RENDER_TARGET_BLEND_DESC ToBlendDesc(const OutputDesc& output) {
    D3D12_RENDER_TARGET_BLEND_DESC b{};
    b.LogicOp = D3D12_LOGIC_OP_NOOP;
    b.SrcBlend = b.SrcBlendAlpha = D3D12_BLEND_ONE;
    b.DestBlend = b.DestBlendAlpha = D3D12_BLEND_ZERO;
    b.BlendOp = b.BlendOpAlpha = D3D12_BLEND_OP_ADD;
    constexpr UINT8 kRgb = D3D12_COLOR_WRITE_ENABLE_RED | D3D12_COLOR_WRITE_ENABLE_GREEN |
                           D3D12_COLOR_WRITE_ENABLE_BLUE;
    const bool debugView = output.renderMask != RenderMask::AmbientOcclusion;
    if (debugView || output.blendMode == BlendMode::OverwriteRGB) {
        b.RenderTargetWriteMask = kRgb;
    } else if (output.blendMode == BlendMode::MultiplyRGB) {
        b.BlendEnable = TRUE;
        b.SrcBlend = D3D12_BLEND_DEST_COLOR;
        b.DestBlend = D3D12_BLEND_ZERO;
        b.SrcBlendAlpha = D3D12_BLEND_ZERO;
        b.DestBlendAlpha = D3D12_BLEND_ONE;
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

core::FrameDesc ToFrameDesc(const InputData& input, const OutputData& output,
                            const core::FrameDesc& backend) {
    core::FrameDesc frame = backend;
    frame.depth = input.depth;
    frame.depthTexture = input.depthTexture.info;
    frame.hasSecondDepth = input.secondDepthTexture.resource != nullptr;
    frame.secondDepthTexture = input.secondDepthTexture.info;
    frame.normals = input.normals;
    frame.normalTexture = input.normalTexture.info;
    frame.output = output.desc;
    frame.outputTexture = output.target.info;
    return frame;
}

}  // namespace hbao::d3d12

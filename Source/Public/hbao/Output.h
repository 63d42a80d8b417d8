// Where the result goes and how it is blended.
#pragma once

#include <cstdint>

namespace hbao {

enum class BlendMode : uint32_t {
    OverwriteRGB,  // dest.rgb = AO, dest.a kept
    MultiplyRGB,   // dest.rgb *= AO, dest.a kept
    Custom,        // CustomBlendState, with source colour (AO, AO, AO, AO)
};

enum class BlendFactor : uint32_t {
    Zero,
    One,
    SrcColor,
    OneMinusSrcColor,
    SrcAlpha,
    OneMinusSrcAlpha,
    DstColor,
    OneMinusDstColor,
    DstAlpha,
    OneMinusDstAlpha,
    ConstantColor,
    OneMinusConstantColor,
};

enum class BlendOp : uint32_t { Add, Subtract, ReverseSubtract, Min, Max };

// The usual fixed-function blend: result = op(src * srcFactor, dst * dstFactor), per channel, then
// only the channels in writeMask (bit 0 red ... bit 3 alpha) are written. Min and Max ignore the
// factors, as in every API.
struct CustomBlendState {
    bool blendEnable = true;
    BlendFactor srcColorFactor = BlendFactor::Zero;
    BlendFactor dstColorFactor = BlendFactor::SrcColor;
    BlendOp colorOp = BlendOp::Add;
    BlendFactor srcAlphaFactor = BlendFactor::Zero;
    BlendFactor dstAlphaFactor = BlendFactor::One;
    BlendOp alphaOp = BlendOp::Add;
    uint32_t writeMask = 0xF;
    float constantColor[4] = {0, 0, 0, 0};
};

// What is drawn: the AO, or a debug view of the view-space normals the AO pass uses, in the
// library's view space (+x right, +y up, +z forward), encoded as n * 0.5 + 0.5. Debug views always
// overwrite RGB and keep alpha, whatever the blend mode.
enum class RenderMask : uint32_t {
    AmbientOcclusion,
    DebugNormals,
    DebugNormalX,
    DebugNormalY,
    DebugNormalZ,
};

struct OutputDesc {
    BlendMode blendMode = BlendMode::OverwriteRGB;
    CustomBlendState customBlend;
    RenderMask renderMask = RenderMask::AmbientOcclusion;
};

// One RenderAO call's output, the same on every RHI: what to write, and where, in the RHI's own
// terms (hbao::vk::OutputData = OutputDataOf<vk::Texture>).
template <typename TargetT>
struct OutputDataOf {
    OutputDesc desc;
    TargetT target;
};

}  // namespace hbao

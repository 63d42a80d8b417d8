#include "RHI/GL/GLConversions.h"

namespace hbao::gl {

const char* OutputQualifier(GLint internalFormat) {
    switch (internalFormat) {
        case GL_RGBA8:
            return "rgba8";
        case GL_RGBA16F:
            return "rgba16f";
        case GL_RGBA32F:
            return "rgba32f";
        default:
            return nullptr;
    }
}

TexelFormat ToTexelFormat(core::TargetFormat format) {
    switch (format) {
        case core::TargetFormat::R16F:
            return {GL_R16F, GL_RED, GL_HALF_FLOAT};
        case core::TargetFormat::R32F:
            return {GL_R32F, GL_RED, GL_FLOAT};
        case core::TargetFormat::RG16F:
            return {GL_RG16F, GL_RG, GL_HALF_FLOAT};
        case core::TargetFormat::RG32F:
            return {GL_RG32F, GL_RG, GL_FLOAT};
        case core::TargetFormat::RGBA16F:
            return {GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT};
    }
    return {GL_NONE, GL_NONE, GL_NONE};
}

bool IsTextureTarget(GLenum target) {
    return target == GL_TEXTURE_2D || target == GL_TEXTURE_2D_MULTISAMPLE;
}

GLenum ToGL(BlendFactor f) {
    switch (f) {
        case BlendFactor::Zero:
            return GL_ZERO;
        case BlendFactor::One:
            return GL_ONE;
        case BlendFactor::SrcColor:
            return GL_SRC_COLOR;
        case BlendFactor::OneMinusSrcColor:
            return GL_ONE_MINUS_SRC_COLOR;
        case BlendFactor::SrcAlpha:
            return GL_SRC_ALPHA;
        case BlendFactor::OneMinusSrcAlpha:
            return GL_ONE_MINUS_SRC_ALPHA;
        case BlendFactor::DstColor:
            return GL_DST_COLOR;
        case BlendFactor::OneMinusDstColor:
            return GL_ONE_MINUS_DST_COLOR;
        case BlendFactor::DstAlpha:
            return GL_DST_ALPHA;
        case BlendFactor::OneMinusDstAlpha:
            return GL_ONE_MINUS_DST_ALPHA;
        case BlendFactor::ConstantColor:
            return GL_CONSTANT_COLOR;
        case BlendFactor::OneMinusConstantColor:
            return GL_ONE_MINUS_CONSTANT_COLOR;
    }
    return GL_ZERO;
}

GLenum ToGL(BlendOp op) {
    switch (op) {
        case BlendOp::Add:
            return GL_FUNC_ADD;
        case BlendOp::Subtract:
            return GL_FUNC_SUBTRACT;
        case BlendOp::ReverseSubtract:
            return GL_FUNC_REVERSE_SUBTRACT;
        case BlendOp::Min:
            return GL_MIN;
        case BlendOp::Max:
            return GL_MAX;
    }
    return GL_FUNC_ADD;
}

core::FrameDesc ToFrameDesc(const InputData& input, const OutputData& output,
                            const core::FrameDesc& backend) {
    core::FrameDesc frame = backend;
    frame.depth = input.depth;
    frame.depthTexture = input.depthTexture.info;
    frame.hasSecondDepth = input.secondDepthTexture.name != 0;
    frame.secondDepthTexture = input.secondDepthTexture.info;
    frame.normals = input.normals;
    frame.normalTexture = input.normalTexture.info;
    frame.output = output.desc;
    frame.outputTexture = output.target.info;
    return frame;
}

}  // namespace hbao::gl

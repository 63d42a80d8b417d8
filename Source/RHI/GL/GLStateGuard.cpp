#include "RHI/GL/GLStateGuard.h"

#include <algorithm>

namespace hbao::gl {
namespace {

// The capabilities a full-screen draw sets, in the order GLStateGuard keeps them.
constexpr GLenum kCapabilities[] = {
    GL_BLEND,        GL_DEPTH_TEST,        GL_STENCIL_TEST, GL_CULL_FACE,
    GL_SCISSOR_TEST, GL_FRAMEBUFFER_SRGB,  GL_DITHER,       GL_SAMPLE_ALPHA_TO_COVERAGE,
    GL_SAMPLE_MASK,  GL_RASTERIZER_DISCARD};

}  // namespace

GLStateGuard::GLStateGuard(const GLFunctions& gl, bool compute, GLuint outputFramebuffer)
    : gl_(gl), compute_(compute), outputFramebuffer_(outputFramebuffer) {
    static_assert(sizeof(kCapabilities) / sizeof(kCapabilities[0]) == kCapabilityCount);
    gl_.GetIntegerv(GL_CURRENT_PROGRAM, &program_);
    gl_.GetIntegerv(GL_ACTIVE_TEXTURE, &activeTexture_);
    gl_.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFramebuffer_);
    gl_.GetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readFramebuffer_);
    for (GLuint unit = 0; unit < kTextureUnitCount; ++unit) {
        gl_.ActiveTexture(GL_TEXTURE0 + unit);
        gl_.GetIntegerv(GL_TEXTURE_BINDING_2D, &texture2D_[unit]);
        gl_.GetIntegerv(GL_TEXTURE_BINDING_2D_ARRAY, &texture2DArray_[unit]);
        gl_.GetIntegerv(GL_TEXTURE_BINDING_2D_MULTISAMPLE, &texture2DMultisample_[unit]);
        if (gl_.BindSampler != nullptr) gl_.GetIntegerv(GL_SAMPLER_BINDING, &sampler_[unit]);
    }
    uniformBuffer_ = Save(GL_UNIFORM_BUFFER_BINDING, GL_UNIFORM_BUFFER_BINDING,
                          GL_UNIFORM_BUFFER_START, GL_UNIFORM_BUFFER_SIZE, kConstantsBinding);
    if (compute_) {
        for (GLuint unit = 0; unit < kImageUnitCount; ++unit) {
            ImageUnit& u = images_[unit];
            gl_.GetIntegeri_v(GL_IMAGE_BINDING_NAME, unit, &u.name);
            gl_.GetIntegeri_v(GL_IMAGE_BINDING_LEVEL, unit, &u.level);
            gl_.GetBooleani_v(GL_IMAGE_BINDING_LAYERED, unit, &u.layered);
            gl_.GetIntegeri_v(GL_IMAGE_BINDING_LAYER, unit, &u.layer);
            gl_.GetIntegeri_v(GL_IMAGE_BINDING_ACCESS, unit, &u.access);
            gl_.GetIntegeri_v(GL_IMAGE_BINDING_FORMAT, unit, &u.format);
        }
        storageBuffer_ =
            Save(GL_SHADER_STORAGE_BUFFER_BINDING, GL_SHADER_STORAGE_BUFFER_BINDING,
                 GL_SHADER_STORAGE_BUFFER_START, GL_SHADER_STORAGE_BUFFER_SIZE, kTilesBinding);
        gl_.GetIntegerv(GL_COPY_WRITE_BUFFER_BINDING, &copyWriteBuffer_);
    }
}

void GLStateGuard::SaveDrawState() {
    if (drawStateSaved_) return;
    drawStateSaved_ = true;
    gl_.GetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertexArray_);
    gl_.GetIntegerv(GL_VIEWPORT, viewport_);
    for (int i = 0; i < kCapabilityCount; ++i)
        capabilities_[i] = gl_.IsEnabled(kCapabilities[i]);
    gl_.GetIntegerv(GL_BLEND_SRC_RGB, &blendSrcRgb_);
    gl_.GetIntegerv(GL_BLEND_DST_RGB, &blendDstRgb_);
    gl_.GetIntegerv(GL_BLEND_SRC_ALPHA, &blendSrcAlpha_);
    gl_.GetIntegerv(GL_BLEND_DST_ALPHA, &blendDstAlpha_);
    gl_.GetIntegerv(GL_BLEND_EQUATION_RGB, &blendEquationRgb_);
    gl_.GetIntegerv(GL_BLEND_EQUATION_ALPHA, &blendEquationAlpha_);
    gl_.GetFloatv(GL_BLEND_COLOR, blendColour_);
    gl_.GetBooleanv(GL_COLOR_WRITEMASK, colourMask_);
    GLint modes[2] = {GL_FILL, GL_FILL};  // core GL reports front and back alike
    gl_.GetIntegerv(GL_POLYGON_MODE, modes);
    polygonMode_ = modes[0];
    if (outputFramebuffer_ != 0) {
        // The output framebuffer's draw buffers: a draw into it selects attachment 0 alone.
        GLint current = 0;
        gl_.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &current);
        gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, outputFramebuffer_);
        GLint count = 0;
        gl_.GetIntegerv(GL_MAX_DRAW_BUFFERS, &count);
        drawBufferCount_ = std::min(count, kMaxDrawBuffers);
        for (GLint i = 0; i < drawBufferCount_; ++i)
            gl_.GetIntegerv(GL_DRAW_BUFFER0 + static_cast<GLenum>(i), &drawBuffers_[i]);
        gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(current));
    }
}

GLStateGuard::IndexedBuffer GLStateGuard::Save(GLenum genericBinding, GLenum indexedBinding,
                                               GLenum start, GLenum size, GLuint index) const {
    IndexedBuffer saved;
    gl_.GetIntegerv(genericBinding, &saved.generic);
    gl_.GetIntegeri_v(indexedBinding, index, &saved.name);
    gl_.GetInteger64i_v(start, index, &saved.start);
    gl_.GetInteger64i_v(size, index, &saved.size);
    return saved;
}

void GLStateGuard::Restore(GLenum target, GLuint index, const IndexedBuffer& saved) const {
    // A binding made with glBindBufferBase reports size 0.
    const GLuint name = static_cast<GLuint>(saved.name);
    if (name == 0 || saved.size == 0) {
        gl_.BindBufferBase(target, index, name);
    } else {
        gl_.BindBufferRange(target, index, name, static_cast<GLintptr>(saved.start),
                            static_cast<GLsizeiptr>(saved.size));
    }
    gl_.BindBuffer(target, static_cast<GLuint>(saved.generic));  // after: indexed binds set it
}

void GLStateGuard::RestoreDrawState() const {
    if (outputFramebuffer_ != 0 && drawBufferCount_ > 0) {
        GLenum buffers[kMaxDrawBuffers];
        for (GLint i = 0; i < drawBufferCount_; ++i)
            buffers[i] = static_cast<GLenum>(drawBuffers_[i]);
        gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, outputFramebuffer_);
        gl_.DrawBuffers(drawBufferCount_, buffers);
    }
    gl_.PolygonMode(GL_FRONT_AND_BACK, static_cast<GLenum>(polygonMode_));
    gl_.ColorMask(colourMask_[0], colourMask_[1], colourMask_[2], colourMask_[3]);
    gl_.BlendColor(blendColour_[0], blendColour_[1], blendColour_[2], blendColour_[3]);
    gl_.BlendEquationSeparate(static_cast<GLenum>(blendEquationRgb_),
                              static_cast<GLenum>(blendEquationAlpha_));
    gl_.BlendFuncSeparate(static_cast<GLenum>(blendSrcRgb_), static_cast<GLenum>(blendDstRgb_),
                          static_cast<GLenum>(blendSrcAlpha_), static_cast<GLenum>(blendDstAlpha_));
    for (int i = 0; i < kCapabilityCount; ++i) {
        if (capabilities_[i] == GL_TRUE) {
            gl_.Enable(kCapabilities[i]);
        } else {
            gl_.Disable(kCapabilities[i]);
        }
    }
    gl_.Viewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
    gl_.BindVertexArray(static_cast<GLuint>(vertexArray_));
}

GLStateGuard::~GLStateGuard() {
    if (drawStateSaved_) RestoreDrawState();
    Restore(GL_UNIFORM_BUFFER, kConstantsBinding, uniformBuffer_);
    if (compute_) {
        Restore(GL_SHADER_STORAGE_BUFFER, kTilesBinding, storageBuffer_);
        gl_.BindBuffer(GL_COPY_WRITE_BUFFER, static_cast<GLuint>(copyWriteBuffer_));
        for (GLuint unit = 0; unit < kImageUnitCount; ++unit) {
            const ImageUnit& u = images_[unit];
            gl_.BindImageTexture(unit, static_cast<GLuint>(u.name), u.level, u.layered, u.layer,
                                 static_cast<GLenum>(u.access), static_cast<GLenum>(u.format));
        }
    }
    for (GLuint unit = 0; unit < kTextureUnitCount; ++unit) {
        gl_.ActiveTexture(GL_TEXTURE0 + unit);
        gl_.BindTexture(GL_TEXTURE_2D, static_cast<GLuint>(texture2D_[unit]));
        gl_.BindTexture(GL_TEXTURE_2D_ARRAY, static_cast<GLuint>(texture2DArray_[unit]));
        gl_.BindTexture(GL_TEXTURE_2D_MULTISAMPLE,
                        static_cast<GLuint>(texture2DMultisample_[unit]));
        if (gl_.BindSampler != nullptr) gl_.BindSampler(unit, static_cast<GLuint>(sampler_[unit]));
    }
    gl_.ActiveTexture(static_cast<GLenum>(activeTexture_));
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(drawFramebuffer_));
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(readFramebuffer_));
    gl_.UseProgram(static_cast<GLuint>(program_));
}

}  // namespace hbao::gl

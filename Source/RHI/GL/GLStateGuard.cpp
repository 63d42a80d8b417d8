#include "RHI/GL/GLStateGuard.h"

namespace hbao::gl {

GLStateGuard::GLStateGuard(const GLFunctions& gl) : gl_(gl) {
    gl_.GetIntegerv(GL_CURRENT_PROGRAM, &program_);
    gl_.GetIntegerv(GL_ACTIVE_TEXTURE, &activeTexture_);
    gl_.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFramebuffer_);
    gl_.GetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readFramebuffer_);
    for (GLuint unit = 0; unit < kTextureUnitCount; ++unit) {
        gl_.ActiveTexture(GL_TEXTURE0 + unit);
        gl_.GetIntegerv(GL_TEXTURE_BINDING_2D, &texture2D_[unit]);
        gl_.GetIntegerv(GL_TEXTURE_BINDING_2D_ARRAY, &texture2DArray_[unit]);
        gl_.GetIntegerv(GL_TEXTURE_BINDING_2D_MULTISAMPLE, &texture2DMultisample_[unit]);
        gl_.GetIntegerv(GL_SAMPLER_BINDING, &sampler_[unit]);
    }
    for (GLuint unit = 0; unit < kImageUnitCount; ++unit) {
        ImageUnit& u = images_[unit];
        gl_.GetIntegeri_v(GL_IMAGE_BINDING_NAME, unit, &u.name);
        gl_.GetIntegeri_v(GL_IMAGE_BINDING_LEVEL, unit, &u.level);
        gl_.GetBooleani_v(GL_IMAGE_BINDING_LAYERED, unit, &u.layered);
        gl_.GetIntegeri_v(GL_IMAGE_BINDING_LAYER, unit, &u.layer);
        gl_.GetIntegeri_v(GL_IMAGE_BINDING_ACCESS, unit, &u.access);
        gl_.GetIntegeri_v(GL_IMAGE_BINDING_FORMAT, unit, &u.format);
    }
    uniformBuffer_ = Save(GL_UNIFORM_BUFFER_BINDING, GL_UNIFORM_BUFFER_BINDING,
                          GL_UNIFORM_BUFFER_START, GL_UNIFORM_BUFFER_SIZE, kConstantsBinding);
    storageBuffer_ =
        Save(GL_SHADER_STORAGE_BUFFER_BINDING, GL_SHADER_STORAGE_BUFFER_BINDING,
             GL_SHADER_STORAGE_BUFFER_START, GL_SHADER_STORAGE_BUFFER_SIZE, kTilesBinding);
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

GLStateGuard::~GLStateGuard() {
    Restore(GL_UNIFORM_BUFFER, kConstantsBinding, uniformBuffer_);
    Restore(GL_SHADER_STORAGE_BUFFER, kTilesBinding, storageBuffer_);
    for (GLuint unit = 0; unit < kImageUnitCount; ++unit) {
        const ImageUnit& u = images_[unit];
        gl_.BindImageTexture(unit, static_cast<GLuint>(u.name), u.level, u.layered, u.layer,
                             static_cast<GLenum>(u.access), static_cast<GLenum>(u.format));
    }
    for (GLuint unit = 0; unit < kTextureUnitCount; ++unit) {
        gl_.ActiveTexture(GL_TEXTURE0 + unit);
        gl_.BindTexture(GL_TEXTURE_2D, static_cast<GLuint>(texture2D_[unit]));
        gl_.BindTexture(GL_TEXTURE_2D_ARRAY, static_cast<GLuint>(texture2DArray_[unit]));
        gl_.BindTexture(GL_TEXTURE_2D_MULTISAMPLE,
                        static_cast<GLuint>(texture2DMultisample_[unit]));
        gl_.BindSampler(unit, static_cast<GLuint>(sampler_[unit]));
    }
    gl_.ActiveTexture(static_cast<GLenum>(activeTexture_));
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(drawFramebuffer_));
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(readFramebuffer_));
    gl_.UseProgram(static_cast<GLuint>(program_));
}

}  // namespace hbao::gl

// Saves every piece of GL state the context touches and puts it back on destruction, so the
// engine's state is the same after RenderAO as before: the program, the active texture unit, the
// texture and sampler bindings of the units the passes use, the image units, the indexed and
// generic uniform and storage buffer bindings the passes use, and the framebuffer bindings.
#pragma once

#include "RHI/GL/GLFunctions.h"

namespace hbao::gl {

// The units the shaders bind (Shaders/HBAOCommon.glsl: samplers use their Vulkan binding number
// as texture unit; images and the tile buffer name their own GL unit).
constexpr GLuint kTextureUnitCount = 10;  // units 0..9
constexpr GLuint kImageUnitCount = 8;     // units 0..7, GL 4.3's minimum
constexpr GLuint kConstantsBinding = 0;   // uniform buffer binding
constexpr GLuint kTilesBinding = 0;       // shader storage buffer binding

class GLStateGuard {
public:
    explicit GLStateGuard(const GLFunctions& gl);
    ~GLStateGuard();
    GLStateGuard(const GLStateGuard&) = delete;
    GLStateGuard& operator=(const GLStateGuard&) = delete;

private:
    struct IndexedBuffer {
        GLint generic = 0;
        GLint name = 0;
        GLint64 start = 0, size = 0;
    };
    struct ImageUnit {
        GLint name = 0, level = 0, layer = 0, access = 0, format = 0;
        GLboolean layered = GL_FALSE;
    };
    IndexedBuffer Save(GLenum genericBinding, GLenum indexedBinding, GLenum start, GLenum size,
                       GLuint index) const;
    void Restore(GLenum target, GLuint index, const IndexedBuffer& saved) const;

    const GLFunctions& gl_;
    GLint program_ = 0, activeTexture_ = 0;
    GLint drawFramebuffer_ = 0, readFramebuffer_ = 0;
    GLint texture2D_[kTextureUnitCount] = {}, texture2DArray_[kTextureUnitCount] = {},
          texture2DMultisample_[kTextureUnitCount] = {}, sampler_[kTextureUnitCount] = {};
    ImageUnit images_[kImageUnitCount];
    IndexedBuffer uniformBuffer_, storageBuffer_;
};

}  // namespace hbao::gl

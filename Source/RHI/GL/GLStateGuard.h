// Saves every piece of GL state the context touches and puts it back on destruction, so the
// engine's state is the same after RenderAO as before: the program, the active texture unit, the
// texture and sampler bindings of the units the passes use, the uniform buffer binding and the
// framebuffer bindings; on the compute path also the image units, the storage buffer binding and
// the copy-write buffer binding (the coverage counters' copy).
// A call that draws (the fragment path, the composite) first calls SaveDrawState for the rest: the
// vertex array, the viewport, the output framebuffer's draw buffers and the fixed-function state
// of a full-screen draw (blend, colour mask, depth, stencil, cull, scissor, polygon mode, sRGB,
// dither, alpha-to-coverage, sample mask, rasterizer discard). A compute call that draws nothing
// queries none of it.
#pragma once

#include "HBAOBindings.h"
#include "RHI/GL/GLFunctions.h"

namespace hbao::gl {

// The units the shaders bind (Shaders/HBAOBindings.h: a sampled slot's texture unit is its slot
// number; storage images and the tile buffer have GL units of their own).
constexpr GLuint kTextureUnitCount = HBAO_SLOT_FINAL_AO + 1;  // the sampled slots: units 1..9
constexpr GLuint kImageUnitCount = 8;                         // units 0..7, GL 4.3's minimum
constexpr GLuint kConstantsBinding = 0;                       // uniform buffer binding
constexpr GLuint kTilesBinding = 0;                           // shader storage buffer binding

class GLStateGuard {
public:
    // outputFramebuffer: the application's framebuffer whose draw buffers a draw may change
    // (0: none).
    GLStateGuard(const GLFunctions& gl, bool compute, GLuint outputFramebuffer);
    ~GLStateGuard();
    GLStateGuard(const GLStateGuard&) = delete;
    // Before the first draw; later calls do nothing.
    void SaveDrawState();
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
    static constexpr int kCapabilityCount = 10;
    static constexpr int kMaxDrawBuffers = 8;
    IndexedBuffer Save(GLenum genericBinding, GLenum indexedBinding, GLenum start, GLenum size,
                       GLuint index) const;
    void Restore(GLenum target, GLuint index, const IndexedBuffer& saved) const;
    void RestoreDrawState() const;

    const GLFunctions& gl_;
    bool compute_;
    bool drawStateSaved_ = false;
    GLuint outputFramebuffer_;
    GLint program_ = 0, activeTexture_ = 0, vertexArray_ = 0;
    GLint drawFramebuffer_ = 0, readFramebuffer_ = 0;
    GLint texture2D_[kTextureUnitCount] = {}, texture2DArray_[kTextureUnitCount] = {},
          texture2DMultisample_[kTextureUnitCount] = {}, sampler_[kTextureUnitCount] = {};
    ImageUnit images_[kImageUnitCount];
    IndexedBuffer uniformBuffer_, storageBuffer_;
    GLint copyWriteBuffer_ = 0;
    GLint viewport_[4] = {};
    GLboolean capabilities_[kCapabilityCount] = {};
    GLint blendSrcRgb_ = 0, blendDstRgb_ = 0, blendSrcAlpha_ = 0, blendDstAlpha_ = 0;
    GLint blendEquationRgb_ = 0, blendEquationAlpha_ = 0;
    GLfloat blendColour_[4] = {};
    GLboolean colourMask_[4] = {};
    GLint polygonMode_ = 0;
    GLint drawBuffers_[kMaxDrawBuffers] = {};
    GLint drawBufferCount_ = 0;
};

}  // namespace hbao::gl

// The GL context's full-screen draws: the composite that writes what image stores cannot (custom
// blend states, renderbuffers, the default framebuffer) and every pass of the fragment path, into
// the context's framebuffer or the application's with the output's blend state.
#include "Core/ResultBuilder.h"
#include "RHI/GL/GLContextImpl.h"
#include "RHI/GL/GLConversions.h"

namespace hbao::gl {

using core::Fail;
using core::Success;

Result ContextImpl::Draw(GLStateGuard& guard, const DrawTarget& target, const OutputDesc* blend,
                         bool debugView) {
    guard.SaveDrawState();
    if (target.own) {
        gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_);
        const GLenum attachment = GL_COLOR_ATTACHMENT0;
        const GLTarget* t = target.colour;
        if (t == nullptr) {
            gl_.FramebufferTexture2D(GL_DRAW_FRAMEBUFFER, attachment, GL_TEXTURE_2D, 0, 0);
        } else if (core::IsLayered(t->desc.id)) {
            gl_.FramebufferTextureLayer(GL_DRAW_FRAMEBUFFER, attachment, t->texture, 0,
                                        target.layer);
        } else {
            gl_.FramebufferTexture2D(GL_DRAW_FRAMEBUFFER, attachment, GL_TEXTURE_2D, t->texture, 0);
        }
        gl_.DrawBuffers(1, &attachment);
        const GLenum status = gl_.CheckFramebufferStatus(GL_DRAW_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            return Fail(Status::GLResourceCreationFailed,
                        "the internal framebuffer is incomplete (0x%04x)", status);
        }
    } else {
        gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, target.framebuffer);
        if (target.framebuffer != 0) {
            const GLenum attachment0 = GL_COLOR_ATTACHMENT0;
            gl_.DrawBuffers(1, &attachment0);
        }
    }
    gl_.Viewport(target.x, target.y, target.width, target.height);
    // A full-screen triangle and nothing else: every test that could drop a fragment is off.
    for (GLenum cap :
         {GL_DEPTH_TEST, GL_STENCIL_TEST, GL_CULL_FACE, GL_SCISSOR_TEST, GL_FRAMEBUFFER_SRGB,
          GL_DITHER, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_MASK, GL_RASTERIZER_DISCARD})
        gl_.Disable(cap);
    gl_.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    SetBlendState(blend, debugView);
    gl_.BindVertexArray(vertexArray_);
    gl_.DrawArrays(GL_TRIANGLES, 0, 3);
    return Success();
}

// The output's blend mode as GL blend state; internal targets are written unblended.
void ContextImpl::SetBlendState(const OutputDesc* blend, bool debugView) {
    if (blend == nullptr) {
        gl_.Disable(GL_BLEND);
        gl_.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    } else if (debugView || blend->blendMode == BlendMode::OverwriteRGB) {
        gl_.Disable(GL_BLEND);
        gl_.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
    } else if (blend->blendMode == BlendMode::MultiplyRGB) {
        gl_.Enable(GL_BLEND);
        gl_.BlendEquationSeparate(GL_FUNC_ADD, GL_FUNC_ADD);
        gl_.BlendFuncSeparate(GL_DST_COLOR, GL_ZERO, GL_ZERO, GL_ONE);
        gl_.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
    } else {
        const CustomBlendState& b = blend->customBlend;
        if (b.blendEnable) {
            gl_.Enable(GL_BLEND);
        } else {
            gl_.Disable(GL_BLEND);
        }
        gl_.BlendEquationSeparate(ToGL(b.colorOp), ToGL(b.alphaOp));
        gl_.BlendFuncSeparate(ToGL(b.srcColorFactor), ToGL(b.dstColorFactor),
                              ToGL(b.srcAlphaFactor), ToGL(b.dstAlphaFactor));
        gl_.BlendColor(b.constantColor[0], b.constantColor[1], b.constantColor[2],
                       b.constantColor[3]);
        gl_.ColorMask((b.writeMask & 1u) != 0, (b.writeMask & 2u) != 0, (b.writeMask & 4u) != 0,
                      (b.writeMask & 8u) != 0);
    }
}

}  // namespace hbao::gl

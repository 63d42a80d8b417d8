// The mini-engine's OpenGL renderer, the GL twin of SceneRenderer: the glTF scene's triangles
// drawn once into a G-buffer (D32F depth, RGBA16F world normals, an RGBA8 lit colour image) and
// once more, without the dynamic nodes, into a second depth texture (HBAO+'s second layer), with
// the same camera matrices, the same lighting and the same clear values as the Vulkan renderer.
//
// The camera's matrices are Vulkan's (reversed-Z, depth in [0,1], NDC y = -1 on the first row):
// the renderer draws with glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE) and depth func GL_GREATER
// into framebuffer objects, so row 0 of every texture in GL memory holds the image row Vulkan's
// row 0 does, and the depths stored are the same numbers. ReadBack gives FrameImages in
// SceneRenderer::ReadBack's row order and value conventions.
//
// Needs a current GL 4.5 context (glClipControl, glCopyImageSubData) for its whole life; every
// failure throws std::runtime_error naming the GL call or the shader and the GL error or log.
#pragma once

#include <cstdint>
#include <vector>

#include "GLTestDevice.h"
#include "GltfScene.h"
#include "SceneRenderer.h"
#include "ViewCamera.h"

namespace hbao::mini {

// The frame's textures (GL_TEXTURE_2D, one level of immutable storage, nearest filtering,
// clamped to edge) and the framebuffers HBAO+'s GL backend renders its outputs into.
struct GLFrameTargets {
    uint32_t width = 0, height = 0;
    GLuint depth = 0;         // GL_DEPTH_COMPONENT32F, reversed-Z
    GLuint secondDepth = 0;   // GL_DEPTH_COMPONENT32F, static geometry only
    GLuint normals = 0;       // GL_RGBA16F world normals (decode scale 1, bias 0), 0 over the sky
    GLuint lit = 0;           // GL_RGBA8 lit colour
    GLuint composite = 0;     // GL_RGBA8: the lit image, then HBAO+ multiplies over it
    GLuint ao = 0;            // GL_RGBA8: HBAO+ writes the AO here
    GLuint debugNormals = 0;  // GL_RGBA8: HBAO+'s normals debug view
    // Each has colour attachment 0 = the texture of its name and nothing else.
    GLuint compositeFramebuffer = 0, aoFramebuffer = 0, debugNormalsFramebuffer = 0;
};

class GLSceneRenderer {
public:
    // Uploads the scene's geometry and compiles the shaders (Shaders/SceneGL.vert, .frag).
    GLSceneRenderer(const hbao::testing::GLFunctions& gl, const GltfScene& scene);
    ~GLSceneRenderer();
    GLSceneRenderer(const GLSceneRenderer&) = delete;
    GLSceneRenderer& operator=(const GLSceneRenderer&) = delete;

    // (Re)creates the targets at that size; nothing happens when the size is the current one.
    void Resize(uint32_t width, uint32_t height);
    const GLFrameTargets& targets() const { return targets_; }

    // Draws the scene: depth, second depth, normals and lit, then the lit image copied into
    // `composite`, and `ao` and `debugNormals` cleared to (1,1,1,1). Sets the GL state it needs
    // (saving nothing) and leaves GL_DRAW_FRAMEBUFFER bound to 0.
    void RenderScene(const ViewCamera& camera);
    // Reads every target back (after HBAO+ has written its outputs), as SceneRenderer::ReadBack.
    FrameImages ReadBack() const;

private:
    void DestroyTargets();
    void Release();

    const hbao::testing::GLFunctions& gl_;
    std::vector<GltfDraw> draws_;
    GLuint vertexArray_ = 0, vertexBuffer_ = 0, indexBuffer_ = 0;
    GLuint gbufferProgram_ = 0, depthOnlyProgram_ = 0;
    GLuint gbufferFramebuffer_ = 0, secondDepthFramebuffer_ = 0;
    GLFrameTargets targets_;
};

}  // namespace hbao::mini

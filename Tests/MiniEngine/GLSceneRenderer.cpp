#include "GLSceneRenderer.h"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <glm/gtc/type_ptr.hpp>
#include <initializer_list>
#include <stdexcept>
#include <string>

#include "SceneGL.glsl.h"  // generated: kSceneGLVert, kSceneGLFrag (Shaders/SceneGL.*)

namespace hbao::mini {

namespace {

using hbao::testing::GLFunctions;

// The uniform locations of Shaders/SceneGL.vert and SceneGL.frag.
constexpr GLint kViewProjectionLocation = 0;
constexpr GLint kBaseColorLocation = 1;
constexpr GLint kCameraPositionLocation = 2;

constexpr GLenum kDepthFormat = GL_DEPTH_COMPONENT32F;
constexpr GLenum kNormalFormat = GL_RGBA16F;
constexpr GLenum kColourFormat = GL_RGBA8;
// SceneRenderer.cpp's clear values.
constexpr float kSkyColour[4] = {0.55f, 0.7f, 0.9f, 1.0f};
constexpr float kNoNormal[4] = {0.0f, 0.0f, 0.0f, 0.0f};
constexpr float kWhite[4] = {1.0f, 1.0f, 1.0f, 1.0f};
constexpr float kFarDepth = 0.0f;  // reversed-Z: 0 is the far plane

const char* ErrorName(GLenum error) {
    switch (error) {
        case GL_INVALID_ENUM:
            return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE:
            return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION:
            return "GL_INVALID_OPERATION";
        case GL_STACK_OVERFLOW:
            return "GL_STACK_OVERFLOW";
        case GL_STACK_UNDERFLOW:
            return "GL_STACK_UNDERFLOW";
        case GL_OUT_OF_MEMORY:
            return "GL_OUT_OF_MEMORY";
        case GL_INVALID_FRAMEBUFFER_OPERATION:
            return "GL_INVALID_FRAMEBUFFER_OPERATION";
        default:
            return "unknown GL error";
    }
}

std::string Hex(unsigned value) {
    char text[16];
    std::snprintf(text, sizeof(text), "0x%04X", value);
    return text;
}

// Throws "GLSceneRenderer: <what> raised GL_INVALID_VALUE (0x0501), ..." when glGetError has
// errors to report; reads every error flag first, so none is left for the next check.
void Check(const GLFunctions& gl, const std::string& what) {
    std::string errors;
    // GL keeps one flag per kind of error; a handful of reads clears them all.
    for (int i = 0; i < 8; ++i) {
        const GLenum error = gl.GetError();
        if (error == GL_NO_ERROR) break;
        errors +=
            std::string(errors.empty() ? "" : ", ") + ErrorName(error) + " (" + Hex(error) + ")";
    }
    if (!errors.empty()) throw std::runtime_error("GLSceneRenderer: " + what + " raised " + errors);
}

GLuint CompileShader(const GLFunctions& gl, GLenum stage, const char* source, const char* name) {
    const GLuint shader = gl.CreateShader(stage);
    Check(gl, std::string("glCreateShader for ") + name);
    gl.ShaderSource(shader, 1, &source, nullptr);
    gl.CompileShader(shader);
    GLint compiled = GL_FALSE;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
    if (!compiled) {
        GLint length = 0;
        gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<size_t>(length > 0 ? length : 1), '\0');
        gl.GetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
        gl.DeleteShader(shader);
        throw std::runtime_error(std::string("GLSceneRenderer: ") + name +
                                 " did not compile: " + log.c_str());
    }
    Check(gl, std::string("glCompileShader for ") + name);
    return shader;
}

// Links the shaders into a program; the shaders are deleted either way.
GLuint LinkProgram(const GLFunctions& gl, std::initializer_list<GLuint> shaders, const char* name) {
    const GLuint program = gl.CreateProgram();
    for (GLuint shader : shaders)
        gl.AttachShader(program, shader);
    gl.LinkProgram(program);
    for (GLuint shader : shaders)
        gl.DeleteShader(shader);  // flagged: freed with the program
    GLint linked = GL_FALSE;
    gl.GetProgramiv(program, GL_LINK_STATUS, &linked);
    if (!linked) {
        GLint length = 0;
        gl.GetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<size_t>(length > 0 ? length : 1), '\0');
        gl.GetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
        gl.DeleteProgram(program);
        throw std::runtime_error(std::string("GLSceneRenderer: the ") + name +
                                 " program did not link: " + log.c_str());
    }
    Check(gl, std::string("glLinkProgram (") + name + ")");
    return program;
}

GLuint CreateTexture(const GLFunctions& gl, GLenum format, uint32_t width, uint32_t height,
                     const char* name) {
    GLuint texture = 0;
    gl.GenTextures(1, &texture);
    gl.BindTexture(GL_TEXTURE_2D, texture);
    gl.TexStorage2D(GL_TEXTURE_2D, 1, format, static_cast<GLsizei>(width),
                    static_cast<GLsizei>(height));
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    try {
        Check(gl, std::string("glTexStorage2D (") + name + ", " + std::to_string(width) + "x" +
                      std::to_string(height) + ")");
    } catch (...) {
        gl.DeleteTextures(1, &texture);
        throw;
    }
    return texture;
}

// A framebuffer with those attachments; throws unless it is complete.
GLuint CreateFramebuffer(const GLFunctions& gl, std::initializer_list<GLuint> colours, GLuint depth,
                         const char* name) {
    GLuint framebuffer = 0;
    gl.GenFramebuffers(1, &framebuffer);
    gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    GLenum attachment = GL_COLOR_ATTACHMENT0;
    std::vector<GLenum> drawBuffers;
    for (GLuint colour : colours) {
        gl.FramebufferTexture(GL_FRAMEBUFFER, attachment, colour, 0);
        drawBuffers.push_back(attachment++);
    }
    if (depth != 0) gl.FramebufferTexture(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, depth, 0);
    if (drawBuffers.empty()) {
        gl.DrawBuffer(GL_NONE);
        gl.ReadBuffer(GL_NONE);
    } else {
        gl.DrawBuffers(static_cast<GLsizei>(drawBuffers.size()), drawBuffers.data());
    }
    const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    try {
        Check(gl, std::string("creating the ") + name + " framebuffer");
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            throw std::runtime_error(std::string("GLSceneRenderer: glCheckFramebufferStatus (") +
                                     name + " framebuffer) returned " + Hex(status));
        }
    } catch (...) {
        gl.DeleteFramebuffers(1, &framebuffer);
        throw;
    }
    return framebuffer;
}

}  // namespace

GLSceneRenderer::GLSceneRenderer(const GLFunctions& gl, const GltfScene& scene)
    : gl_(gl), draws_(scene.draws) {
    try {
        Check(gl_, "a GL call before GLSceneRenderer (an error flag was already set)");
        // Static geometry: the mini-engine's scenes are small and drawn a few times.
        const size_t vertexBytes = std::max<size_t>(scene.vertices.size(), 1) * sizeof(GltfVertex);
        const size_t indexBytes = std::max<size_t>(scene.indices.size(), 1) * sizeof(uint32_t);
        gl_.GenVertexArrays(1, &vertexArray_);
        gl_.BindVertexArray(vertexArray_);
        gl_.GenBuffers(1, &vertexBuffer_);
        gl_.BindBuffer(GL_ARRAY_BUFFER, vertexBuffer_);
        gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertexBytes),
                       scene.vertices.empty() ? nullptr : scene.vertices.data(), GL_STATIC_DRAW);
        gl_.GenBuffers(1, &indexBuffer_);
        // The element array binding is the vertex array's.
        gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer_);
        gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indexBytes),
                       scene.indices.empty() ? nullptr : scene.indices.data(), GL_STATIC_DRAW);
        Check(gl_, "glBufferData (scene vertices and indices)");
        gl_.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(GltfVertex),
                                reinterpret_cast<const void*>(offsetof(GltfVertex, position)));
        gl_.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(GltfVertex),
                                reinterpret_cast<const void*>(offsetof(GltfVertex, normal)));
        gl_.EnableVertexAttribArray(0);
        gl_.EnableVertexAttribArray(1);
        gl_.BindVertexArray(0);
        gl_.BindBuffer(GL_ARRAY_BUFFER, 0);
        Check(gl_, "glVertexAttribPointer (the scene's vertex array)");

        const GLuint vert = CompileShader(gl_, GL_VERTEX_SHADER, kSceneGLVert, "SceneGL.vert");
        GLuint frag = 0;
        try {
            frag = CompileShader(gl_, GL_FRAGMENT_SHADER, kSceneGLFrag, "SceneGL.frag");
        } catch (...) {
            gl_.DeleteShader(vert);
            throw;
        }
        gbufferProgram_ = LinkProgram(gl_, {vert, frag}, "G-buffer");
        // The second layer: depth only, the vertex stage alone (as SceneRenderer's pipeline).
        depthOnlyProgram_ =
            LinkProgram(gl_, {CompileShader(gl_, GL_VERTEX_SHADER, kSceneGLVert, "SceneGL.vert")},
                        "second depth layer");
    } catch (...) {
        Release();
        throw;
    }
}

GLSceneRenderer::~GLSceneRenderer() {
    Release();
}

void GLSceneRenderer::Release() {
    DestroyTargets();
    if (gbufferProgram_ != 0) gl_.DeleteProgram(gbufferProgram_);
    if (depthOnlyProgram_ != 0) gl_.DeleteProgram(depthOnlyProgram_);
    gbufferProgram_ = depthOnlyProgram_ = 0;
    if (vertexArray_ != 0) gl_.DeleteVertexArrays(1, &vertexArray_);
    for (GLuint* buffer : {&vertexBuffer_, &indexBuffer_}) {
        if (*buffer != 0) gl_.DeleteBuffers(1, buffer);
        *buffer = 0;
    }
    vertexArray_ = 0;
}

void GLSceneRenderer::DestroyTargets() {
    GLFrameTargets& t = targets_;
    for (GLuint* framebuffer :
         {&gbufferFramebuffer_, &secondDepthFramebuffer_, &t.compositeFramebuffer, &t.aoFramebuffer,
          &t.debugNormalsFramebuffer}) {
        if (*framebuffer != 0) gl_.DeleteFramebuffers(1, framebuffer);
        *framebuffer = 0;
    }
    for (GLuint* texture :
         {&t.depth, &t.secondDepth, &t.normals, &t.lit, &t.composite, &t.ao, &t.debugNormals}) {
        if (*texture != 0) gl_.DeleteTextures(1, texture);
        *texture = 0;
    }
    t = GLFrameTargets{};
}

void GLSceneRenderer::Resize(uint32_t width, uint32_t height) {
    if (width == targets_.width && height == targets_.height) return;
    DestroyTargets();
    try {
        GLFrameTargets& t = targets_;
        t.depth = CreateTexture(gl_, kDepthFormat, width, height, "depth");
        t.secondDepth = CreateTexture(gl_, kDepthFormat, width, height, "second depth");
        t.normals = CreateTexture(gl_, kNormalFormat, width, height, "normals");
        t.lit = CreateTexture(gl_, kColourFormat, width, height, "lit");
        t.composite = CreateTexture(gl_, kColourFormat, width, height, "composite");
        t.ao = CreateTexture(gl_, kColourFormat, width, height, "ao");
        t.debugNormals = CreateTexture(gl_, kColourFormat, width, height, "debug normals");
        gbufferFramebuffer_ = CreateFramebuffer(gl_, {t.normals, t.lit}, t.depth, "G-buffer");
        secondDepthFramebuffer_ = CreateFramebuffer(gl_, {}, t.secondDepth, "second depth");
        t.compositeFramebuffer = CreateFramebuffer(gl_, {t.composite}, 0, "composite");
        t.aoFramebuffer = CreateFramebuffer(gl_, {t.ao}, 0, "ao");
        t.debugNormalsFramebuffer = CreateFramebuffer(gl_, {t.debugNormals}, 0, "debug normals");
        t.width = width;
        t.height = height;
    } catch (...) {
        DestroyTargets();
        throw;
    }
}

void GLSceneRenderer::RenderScene(const ViewCamera& camera) {
    const GLFrameTargets& t = targets_;
    if (t.width == 0 || t.height == 0)
        throw std::runtime_error("GLSceneRenderer: RenderScene before Resize");
    Check(gl_, "a GL call before GLSceneRenderer::RenderScene (an error flag was already set)");

    // The fixed-function state of SceneRenderer's pipelines. The camera's matrices are Vulkan's:
    // clip z in [0, w], and NDC y = -1 on window y = 0, which for a framebuffer object is memory
    // row 0, as Vulkan's framebuffer y = 0 is.
    gl_.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    gl_.DepthRangef(0.0f, 1.0f);
    gl_.Viewport(0, 0, static_cast<GLsizei>(t.width), static_cast<GLsizei>(t.height));
    gl_.Enable(GL_DEPTH_TEST);
    gl_.DepthFunc(GL_GREATER);  // reversed-Z
    gl_.DepthMask(GL_TRUE);
    gl_.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    // No culling (glTF winding is not trusted, Scene.frag), as VK_CULL_MODE_NONE. The front face
    // follows VK_FRONT_FACE_COUNTER_CLOCKWISE all the same: Vulkan's area sign is the opposite of
    // GL's over the same framebuffer coordinates, so Vulkan's counter-clockwise is GL's GL_CW.
    gl_.Disable(GL_CULL_FACE);
    gl_.FrontFace(GL_CW);
    gl_.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    for (GLenum off : {GL_BLEND, GL_SCISSOR_TEST, GL_STENCIL_TEST, GL_DEPTH_CLAMP,
                       GL_POLYGON_OFFSET_FILL, GL_RASTERIZER_DISCARD, GL_SAMPLE_ALPHA_TO_COVERAGE,
                       GL_SAMPLE_COVERAGE, GL_SAMPLE_MASK, GL_FRAMEBUFFER_SRGB})
        gl_.Disable(off);
    Check(gl_, "setting the scene pass's state (glClipControl, glDepthFunc, ...)");

    const glm::mat4 viewProjection(camera.projection * camera.view);
    // An orthographic camera has no eye: a point far behind it along the view direction gives
    // the same side test for every visible surface.
    const glm::dvec3 eye = camera.orthographic ? camera.eye - camera.forward * 1e6 : camera.eye;
    const float cameraPosition[4] = {float(eye.x), float(eye.y), float(eye.z), 0.0f};

    const auto drawAll = [&](GLuint program, bool staticOnly) {
        gl_.UseProgram(program);
        gl_.UniformMatrix4fv(kViewProjectionLocation, 1, GL_FALSE, glm::value_ptr(viewProjection));
        if (!staticOnly) gl_.Uniform4fv(kCameraPositionLocation, 1, cameraPosition);
        gl_.BindVertexArray(vertexArray_);
        for (const GltfDraw& draw : draws_) {
            if (staticOnly && draw.dynamic) continue;
            if (!staticOnly) gl_.Uniform4fv(kBaseColorLocation, 1, draw.baseColor);
            gl_.DrawElements(
                GL_TRIANGLES, static_cast<GLsizei>(draw.indexCount), GL_UNSIGNED_INT,
                reinterpret_cast<const void*>(size_t{draw.firstIndex} * sizeof(uint32_t)));
        }
        gl_.BindVertexArray(0);
        gl_.UseProgram(0);
    };

    gl_.BindFramebuffer(GL_FRAMEBUFFER, gbufferFramebuffer_);
    gl_.ClearBufferfv(GL_COLOR, 0, kNoNormal);
    gl_.ClearBufferfv(GL_COLOR, 1, kSkyColour);
    gl_.ClearBufferfv(GL_DEPTH, 0, &kFarDepth);
    Check(gl_, "glClearBufferfv (G-buffer)");
    drawAll(gbufferProgram_, false);
    Check(gl_, "glDrawElements (G-buffer)");

    gl_.BindFramebuffer(GL_FRAMEBUFFER, secondDepthFramebuffer_);
    gl_.ClearBufferfv(GL_DEPTH, 0, &kFarDepth);
    drawAll(depthOnlyProgram_, true);
    Check(gl_, "glDrawElements (second depth layer)");

    gl_.CopyImageSubData(t.lit, GL_TEXTURE_2D, 0, 0, 0, 0, t.composite, GL_TEXTURE_2D, 0, 0, 0, 0,
                         static_cast<GLsizei>(t.width), static_cast<GLsizei>(t.height), 1);
    Check(gl_, "glCopyImageSubData (lit to composite)");
    // The AO targets start cleared to white: a view HBAO+ skips (r.HBAO.Enable 0) reads as no
    // occlusion rather than as stale memory.
    for (GLuint framebuffer : {t.aoFramebuffer, t.debugNormalsFramebuffer}) {
        gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        gl_.ClearBufferfv(GL_COLOR, 0, kWhite);
    }
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    Check(gl_, "glClearBufferfv (ao, debug normals)");
}

FrameImages GLSceneRenderer::ReadBack() const {
    const GLFrameTargets& t = targets_;
    const uint32_t w = t.width, h = t.height;
    if (w == 0 || h == 0) throw std::runtime_error("GLSceneRenderer: ReadBack before Resize");
    const size_t texels = size_t{w} * h;
    // HBAO+'s compute passes write ao, composite and debugNormals with image stores.
    gl_.MemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
    // Tightly packed rows into client memory.
    gl_.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 4);
    gl_.PixelStorei(GL_PACK_ROW_LENGTH, 0);
    gl_.PixelStorei(GL_PACK_SKIP_ROWS, 0);
    gl_.PixelStorei(GL_PACK_SKIP_PIXELS, 0);
    gl_.PixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
    Check(gl_, "glPixelStorei (pack state for the readback)");

    std::vector<uint8_t> bytes(texels * 4);
    const auto readRgba8 = [&](GLuint texture, const char* name) {
        gl_.BindTexture(GL_TEXTURE_2D, texture);
        gl_.GetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
        gl_.BindTexture(GL_TEXTURE_2D, 0);
        Check(gl_, std::string("glGetTexImage (") + name + ")");
    };
    const auto rgba = [&](GLuint texture, const char* name) {
        readRgba8(texture, name);
        Image<Float4> image(w, h);
        const uint8_t* p = bytes.data();
        for (size_t i = 0; i < texels; ++i)
            image.texels[i] = {p[4 * i] / 255.0f, p[4 * i + 1] / 255.0f, p[4 * i + 2] / 255.0f,
                               p[4 * i + 3] / 255.0f};
        return image;
    };
    const auto depth = [&](GLuint texture, const char* name) {
        std::vector<float> d(texels);
        gl_.BindTexture(GL_TEXTURE_2D, texture);
        gl_.GetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
        gl_.BindTexture(GL_TEXTURE_2D, 0);
        Check(gl_, std::string("glGetTexImage (") + name + ")");
        Image<double> image(w, h);
        for (size_t i = 0; i < texels; ++i)
            image.texels[i] = d[i];
        return image;
    };

    FrameImages images;
    readRgba8(t.ao, "ao");
    images.ao = Image<double>(w, h);
    for (size_t i = 0; i < texels; ++i)
        images.ao.texels[i] = bytes[4 * i] / 255.0;
    images.lit = rgba(t.lit, "lit");
    images.composite = rgba(t.composite, "composite");
    images.debugNormals = rgba(t.debugNormals, "debug normals");
    images.depth = depth(t.depth, "depth");
    images.secondDepth = depth(t.secondDepth, "second depth");
    return images;
}

}  // namespace hbao::mini

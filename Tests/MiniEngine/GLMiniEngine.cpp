#include "GLMiniEngine.h"

#include <cstdio>
#include <stdexcept>

namespace hbao::mini {

GLMiniEngine::GLMiniEngine(const PluginStartup& startup)
    : device_(std::make_unique<hbao::testing::GLTestDevice>()) {
    if (!device_->ok()) throw std::runtime_error("OpenGL through EGL: " + device_->error());
    gl_ = &device_->gl();
    glDevice_.getProcAddress = &hbao::testing::GLTestDevice::GetProcAddress;
    StartOnContext(startup);
}

GLMiniEngine::GLMiniEngine(const PluginStartup& startup, GetProcAddress getProcAddress,
                           void* user) {
    std::string missing;
    if (!hbao::testing::LoadGLFunctions(getProcAddress, user, &callerGl_, &missing))
        throw std::runtime_error("the OpenGL context has no " + missing);
    gl_ = &callerGl_;
    GLint major = 0, minor = 0;
    gl_->GetIntegerv(GL_MAJOR_VERSION, &major);
    gl_->GetIntegerv(GL_MINOR_VERSION, &minor);
    if (major * 10 + minor < 45)
        throw std::runtime_error("the OpenGL context is " + std::to_string(major) + "." +
                                 std::to_string(minor) + ", the GL engine needs 4.5");
    // KHR_debug is core in 4.5; synchronous, so a message arrives during the call that caused it.
    gl_->Enable(GL_DEBUG_OUTPUT);
    gl_->Enable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    gl_->DebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
    gl_->DebugMessageCallback(&GLMiniEngine::OnDebugMessage, this);
    debugCallback_ = true;
    glDevice_.getProcAddress = getProcAddress;
    glDevice_.user = user;
    try {
        StartOnContext(startup);
    } catch (...) {
        gl_->DebugMessageCallback(nullptr, nullptr);  // no destructor runs to take it back
        throw;
    }
}

void GLMiniEngine::StartOnContext(const PluginStartup& startup) {
    glDevice_.framesInFlight = 1;  // every frame is read back or finished
    glDevice_.enableTimestamps = true;
    StartPlugin(startup);
}

GLMiniEngine::~GLMiniEngine() {
    plugin_.ShutDown();  // the plugin's GL objects go while the context is current
    renderer_.reset();
    if (debugCallback_) gl_->DebugMessageCallback(nullptr, nullptr);
}

void APIENTRY GLMiniEngine::OnDebugMessage(GLenum source, GLenum type, GLuint id, GLenum severity,
                                           GLsizei length, const GLchar* message,
                                           const void* user) {
    // What GLTestDevice records (GLTestDevice.h); the enums are given as numbers.
    if (severity != GL_DEBUG_SEVERITY_HIGH && severity != GL_DEBUG_SEVERITY_MEDIUM &&
        type != GL_DEBUG_TYPE_ERROR && type != GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR &&
        type != GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR)
        return;
    char head[128];
    std::snprintf(head, sizeof(head),
                  "GL debug message: source 0x%04X, type 0x%04X, id %u, severity 0x%04X: ", source,
                  type, id, severity);
    auto* engine = const_cast<GLMiniEngine*>(static_cast<const GLMiniEngine*>(user));
    engine->messages_.push_back(
        head + (length < 0 ? std::string(message) : std::string(message, size_t(length))));
}

std::vector<std::string> GLMiniEngine::DriverMessages() const {
    return device_ ? device_->messages() : messages_;
}

const GLFrameTargets* GLMiniEngine::Targets() const {
    return renderer_ ? &renderer_->targets() : nullptr;
}

std::string GLMiniEngine::DeviceName() const {
    GLint major = 0, minor = 0;
    gl_->GetIntegerv(GL_MAJOR_VERSION, &major);
    gl_->GetIntegerv(GL_MINOR_VERSION, &minor);
    const GLubyte* renderer = gl_->GetString(GL_RENDERER);
    return std::string(renderer ? reinterpret_cast<const char*>(renderer) : "?") + " (OpenGL " +
           std::to_string(major) + "." + std::to_string(minor) + ")";
}

void GLMiniEngine::LoadScene(const GltfScene& scene) {
    renderer_.reset();
    renderer_ = std::make_unique<GLSceneRenderer>(*gl_, scene);
}

FrameResult GLMiniEngine::RenderFrame(const FrameRequest& request) {
    FrameResult result;
    if (!renderer_ || !PassRegistered()) {
        result.status = NothingToRender();
        return result;
    }
    renderer_->Resize(request.width, request.height);
    renderer_->RenderScene(request.camera);
    const GLFrameTargets& t = renderer_->targets();
    const TextureInfo size{t.width, t.height, 1};

    plugin::GLView view;
    view.input.depth.type = DepthType::HardwareDepths;
    view.input.depth.projection = request.camera.ForLibrary();
    view.input.depth.metersToViewSpaceUnits = 1.0f;
    view.input.depthTexture = {GL_TEXTURE_2D, t.depth, size};
    view.input.secondDepthTexture = {GL_TEXTURE_2D, t.secondDepth, size};
    if (request.gbufferNormals) {
        view.input.normals.enable = true;
        view.input.normals.worldToView = request.camera.WorldToViewForLibrary();
        view.input.normalTexture = {GL_TEXTURE_2D, t.normals, size};
    }
    view.output.target.info = size;
    result.status = RenderViews(view, request, [&t](plugin::GLView& v, FrameImage image) {
        v.output.target.framebuffer = image == FrameImage::AO ? t.aoFramebuffer
                                      : image == FrameImage::DebugNormals
                                          ? t.debugNormalsFramebuffer
                                          : t.compositeFramebuffer;
    });
    if (device_) {
        device_->Finish();  // also records a GL error glGetError reports
    } else {
        gl_->Finish();
    }
    if (!result.status) return result;
    result.status = plugin_.GetTimings(&result.timings);
    if (result.status) result.status = plugin_.GetCoverage(&result.coverage);
    if (request.readBack) result.images = renderer_->ReadBack();
    return result;
}

}  // namespace hbao::mini

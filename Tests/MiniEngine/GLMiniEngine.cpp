#include "GLMiniEngine.h"

#include <stdexcept>

#include "Core/ResultBuilder.h"

namespace hbao::mini {

GLMiniEngine::GLMiniEngine(const PluginStartup& startup)
    : device_(std::make_unique<hbao::testing::GLTestDevice>()) {
    if (!device_->ok()) throw std::runtime_error("OpenGL through EGL: " + device_->error());
    glDevice_.getProcAddress = &hbao::testing::GLTestDevice::GetProcAddress;
    glDevice_.framesInFlight = 1;  // every frame is read back or finished
    glDevice_.enableTimestamps = true;
    StartPlugin(startup);
}

GLMiniEngine::~GLMiniEngine() {
    plugin_.ShutDown();  // the plugin's GL objects go while the context is current
    renderer_.reset();
}

std::string GLMiniEngine::DeviceName() const {
    return device_->renderer() + " (OpenGL " + std::to_string(device_->majorVersion()) + "." +
           std::to_string(device_->minorVersion()) + ")";
}

void GLMiniEngine::LoadScene(const GltfScene& scene) {
    renderer_.reset();
    renderer_ = std::make_unique<GLSceneRenderer>(device_->gl(), scene);
}

FrameResult GLMiniEngine::RenderFrame(const FrameRequest& request) {
    FrameResult result;
    if (!renderer_ || !PassRegistered()) {
        result.status = core::Fail(Status::NullArgument, "no scene loaded or no post-process pass");
        return result;
    }
    renderer_->Resize(request.width, request.height);
    renderer_->RenderScene(request.camera);
    const GLFrameTargets& t = renderer_->targets();
    const TextureInfo size{t.width, t.height, 1};

    plugin_.BeginFrame();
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
    // As the Vulkan engine: the AO alone, the normals debug view, then AO multiplied over lit.
    view.output.framebuffer = t.aoFramebuffer;
    view.output.info = size;
    result.status = plugin_.RenderView(view);
    if (result.status && request.debugNormals) {
        plugin::ViewSettings debug = plugin_.Console().Snapshot();
        debug.debugView = RenderMask::DebugNormals;
        plugin::GLView debugView = view;
        debugView.settings = &debug;
        debugView.output.framebuffer = t.debugNormalsFramebuffer;
        result.status = plugin_.RenderView(debugView);
    }
    if (result.status && request.composite) {
        view.output.desc.blendMode = BlendMode::MultiplyRGB;
        view.output.framebuffer = t.compositeFramebuffer;
        result.status = plugin_.RenderView(view);
    }
    device_->Finish();
    if (!result.status) return result;
    result.status = plugin_.GetTimings(&result.timings);
    if (request.readBack) result.images = renderer_->ReadBack();
    return result;
}

}  // namespace hbao::mini

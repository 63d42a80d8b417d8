// The reference engine on OpenGL (--rhi gl): a GL 4.5 core context (its own headless one through
// EGL, surfaceless, Mesa llvmpipe here, or the caller's, e.g. the windowed mode's GLFW window),
// GLSceneRenderer for the scene, and the HBAO+ plugin through its GL adapter. Its textures hold
// the same rows as the Vulkan engine's (GLSceneRenderer.h), so HBAO+ gets the same projection
// description on both, and the scene tests compare the two.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "FrameEngine.h"
#include "GLSceneRenderer.h"
#include "GLTestDevice.h"

namespace hbao::mini {

class GLMiniEngine final : public FrameEngine {
public:
    using GetProcAddress = void* (*)(const char* name, void* user);

    // On its own headless context (GLTestDevice). Throws std::runtime_error saying why it cannot
    // start (no EGL device, the plugin refused).
    explicit GLMiniEngine(const PluginStartup& startup);
    // On the caller's GL 4.5 context, current on this thread for the engine's whole life; every
    // entry point comes from getProcAddress(name, user). When the context has KHR_debug output
    // (a debug context), the engine collects its messages as GLTestDevice does: errors,
    // deprecated and undefined behaviour, high and medium severity. Throws std::runtime_error
    // saying what is missing or that the plugin refused.
    GLMiniEngine(const PluginStartup& startup, GetProcAddress getProcAddress, void* user);
    ~GLMiniEngine() override;

    void LoadScene(const GltfScene& scene) override;
    FrameResult RenderFrame(const FrameRequest& request) override;
    std::string DeviceName() const override;
    std::vector<std::string> DriverMessages() const override;

    // The context's entry points, and the frame's textures once a frame has been rendered
    // (after RenderFrame, HBAO+'s outputs are in them; null before the first frame).
    const hbao::testing::GLFunctions& gl() const { return *gl_; }
    const GLFrameTargets* Targets() const;

    // plugin::EngineAdapter
    plugin::Rhi GetRhi() const override { return plugin::Rhi::OpenGL; }
    const plugin::GLDevice* GetGLDevice() const override { return &glDevice_; }

private:
    static void APIENTRY OnDebugMessage(GLenum source, GLenum type, GLuint id, GLenum severity,
                                        GLsizei length, const GLchar* message, const void* user);
    void StartOnContext(const PluginStartup& startup);

    std::unique_ptr<hbao::testing::GLTestDevice> device_;  // null on the caller's context
    hbao::testing::GLFunctions callerGl_;                  // the caller's context's entry points
    const hbao::testing::GLFunctions* gl_ = nullptr;
    std::vector<std::string> messages_;  // KHR_debug on the caller's context
    bool debugCallback_ = false;
    plugin::GLDevice glDevice_;
    std::unique_ptr<GLSceneRenderer> renderer_;
};

}  // namespace hbao::mini

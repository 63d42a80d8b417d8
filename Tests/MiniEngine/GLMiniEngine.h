// The reference engine on OpenGL (--rhi gl): a headless GL 4.5 core context through EGL
// (surfaceless, Mesa llvmpipe here), GLSceneRenderer for the scene, and the HBAO+ plugin through
// its GL adapter. Its textures hold the same rows as the Vulkan engine's (GLSceneRenderer.h), so
// HBAO+ gets the same projection description on both, and the scene tests compare the two.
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
    // Throws std::runtime_error saying why it cannot start (no EGL device, the plugin refused).
    explicit GLMiniEngine(const PluginStartup& startup);
    ~GLMiniEngine() override;

    void LoadScene(const GltfScene& scene) override;
    FrameResult RenderFrame(const FrameRequest& request) override;
    std::string DeviceName() const override;
    std::vector<std::string> DriverMessages() const override { return device_->messages(); }

    hbao::testing::GLTestDevice& Device() { return *device_; }

    // plugin::EngineAdapter
    plugin::Rhi GetRhi() const override { return plugin::Rhi::OpenGL; }
    const plugin::GLDevice* GetGLDevice() const override { return &glDevice_; }

private:
    std::unique_ptr<hbao::testing::GLTestDevice> device_;
    plugin::GLDevice glDevice_;
    std::unique_ptr<GLSceneRenderer> renderer_;
};

}  // namespace hbao::mini

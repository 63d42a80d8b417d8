// The reference engine: owns the Vulkan device, the scene renderer and the HBAO+ plugin, and
// talks to HBAO+ only through the plugin (start-up, console variables, one RenderView per view),
// exactly as an engine integrating the package would.
#pragma once

#include <hbao_plugin/HBAOPlugin.h>

#include <memory>
#include <string>
#include <vector>

#include "GltfScene.h"
#include "RenderDevice.h"
#include "SceneRenderer.h"
#include "ViewCamera.h"

namespace hbao::mini {

struct EngineOptions {
    DeviceOptions device;
    std::string descriptorPath;          // plugin.json
    std::string configDirectory;         // Config/
    std::string userConfig;              // an optional ini on top
    std::vector<std::string> arguments;  // the command line, for the plugin's -cvar overrides
    bool printInfo = true;               // the plugin's info lines on stdout
};

struct FrameRequest {
    ViewCamera camera;
    uint32_t width = 640, height = 360;
    bool gbufferNormals = true;  // hand HBAO+ the G-buffer's normals; off: it rebuilds them
    bool composite = true;       // the frame's main view: AO multiplied over the lit image
    bool debugNormals = false;   // also HBAO+'s normals debug view
    bool readBack = false;
};

struct FrameResult {
    Result status;
    PassTimings timings;  // of the frame's last view (the composite when there is one)
    FrameImages images;   // when readBack
};

class MiniEngine final : public plugin::EngineAdapter {
public:
    // Throws std::runtime_error (VulkanError for the device) saying why it cannot start.
    explicit MiniEngine(const EngineOptions& options);
    ~MiniEngine() override;

    void LoadScene(const GltfScene& scene);
    FrameResult RenderFrame(const FrameRequest& request);

    plugin::HBAOPlugin& Plugin() { return plugin_; }
    RenderDevice& Device() { return *device_; }
    SceneRenderer* Renderer() { return renderer_.get(); }
    // The plugin's warning and error lines so far.
    const std::vector<std::string>& Problems() const { return problems_; }

    // Records the frame's views into `commandBuffer` (the windowed mode submits it itself).
    Result RecordViews(VkCommandBuffer commandBuffer, const FrameRequest& request);

    // plugin::EngineAdapter
    plugin::Rhi GetRhi() const override { return plugin::Rhi::Vulkan; }
    const plugin::VulkanDevice* GetVulkanDevice() const override { return &vulkanDevice_; }
    void RegisterPostProcessPass(plugin::InjectionPoint point, const char* passName) override;
    void Log(plugin::LogLevel level, const char* message) override;

private:
    std::unique_ptr<RenderDevice> device_;
    plugin::VulkanDevice vulkanDevice_;
    std::unique_ptr<SceneRenderer> renderer_;
    plugin::HBAOPlugin plugin_;
    std::vector<std::string> arguments_;
    std::vector<const char*> argv_;
    std::vector<std::string> problems_;
    bool printInfo_ = true;
    bool passRegistered_ = false;
};

}  // namespace hbao::mini

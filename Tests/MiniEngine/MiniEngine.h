// The reference engine on Vulkan: owns the device, the scene renderer and the HBAO+ plugin, and
// talks to HBAO+ only through the plugin (start-up, console variables, one RenderView per view),
// exactly as an engine integrating the package would.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "FrameEngine.h"
#include "RenderDevice.h"

namespace hbao::mini {

struct EngineOptions : PluginStartup {
    DeviceOptions device;
};

class MiniEngine final : public FrameEngine {
public:
    // Throws std::runtime_error (VulkanError for the device) saying why it cannot start.
    explicit MiniEngine(const EngineOptions& options);
    ~MiniEngine() override;

    void LoadScene(const GltfScene& scene) override;
    FrameResult RenderFrame(const FrameRequest& request) override;
    std::string DeviceName() const override { return device_->properties().deviceName; }
    std::vector<std::string> DriverMessages() const override {
        return device_->validationMessages();
    }

    RenderDevice& Device() { return *device_; }
    SceneRenderer* Renderer() { return renderer_.get(); }

    // Records the frame's views into `commandBuffer` (the windowed mode submits it itself).
    Result RecordViews(VkCommandBuffer commandBuffer, const FrameRequest& request);

    // plugin::EngineAdapter
    plugin::Rhi GetRhi() const override { return plugin::Rhi::Vulkan; }
    const plugin::VulkanDevice* GetVulkanDevice() const override { return &vulkanDevice_; }

private:
    std::unique_ptr<RenderDevice> device_;
    plugin::VulkanDevice vulkanDevice_;
    std::unique_ptr<SceneRenderer> renderer_;
};

}  // namespace hbao::mini

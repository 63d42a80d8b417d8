#include <hbao_plugin/ConfigFile.h>
#include <hbao_plugin/ConsoleCommands.h>
#include <hbao_plugin/HBAOPlugin.h>

#include <algorithm>
#include <string>

#include "Core/ResultBuilder.h"

namespace hbao::plugin {

const char* RhiName(Rhi rhi) {
    switch (rhi) {
        case Rhi::Vulkan:
            return "Vulkan";
        case Rhi::OpenGL:
            return "OpenGL";
        case Rhi::D3D11:
            return "D3D11";
        case Rhi::D3D12:
            return "D3D12";
    }
    return "unknown";
}

HBAOPlugin::~HBAOPlugin() {
    ShutDown();
}

Result HBAOPlugin::StartUp(EngineAdapter& engine, const StartupOptions& options) {
    if (engine_ != nullptr)
        return core::Fail(Status::NullArgument, "the plugin is already started");
    const auto refuse = [&engine](Status status, const std::string& why) {
        engine.Log(LogLevel::Error, ("HBAO+ does not start: " + why).c_str());
        return core::Fail(status, "%s", why.c_str());
    };
    const DescriptorResult descriptor = LoadPluginDescriptor(options.descriptorPath, &descriptor_);
    if (!descriptor.ok) return refuse(Status::InvalidPluginDescriptor, descriptor.message);
    const Rhi rhi = engine.GetRhi();
    const bool listed = std::any_of(
        descriptor_.modules.begin(), descriptor_.modules.end(), [rhi](const PluginModule& m) {
            return std::find(m.rhis.begin(), m.rhis.end(), RhiName(rhi)) != m.rhis.end();
        });
    if (!listed) {
        return refuse(Status::InvalidEnumValue, std::string("the engine renders with ") +
                                                    RhiName(rhi) +
                                                    ", which plugin.json does not list");
    }
    if (rhi != Rhi::Vulkan) {
        return refuse(Status::MissingDeviceFeature,
                      std::string("the ") + RhiName(rhi) + " backend is not built yet");
    }
    if (engine.GetVulkanDevice() == nullptr) {
        return refuse(Status::NullArgument, "the engine gave no Vulkan device");
    }

    // Defaults, then presets, then the user's file, then the command line: each source with its
    // priority, so the order of arrival does not matter.
    const auto report = [&engine](const LoadReport& r) {
        for (const std::string& problem : r.problems)
            engine.Log(LogLevel::Warning, problem.c_str());
    };
    report(LoadConfigFile(console_, options.configDirectory + "/DefaultHBAO.ini", "SystemSettings",
                          SetBy::Default));
    report(LoadQualityPresets(console_, options.configDirectory + "/HBAOQualityPresets.ini"));
    if (!options.userConfig.empty()) {
        report(LoadConfigFile(console_, options.userConfig, "SystemSettings", SetBy::ConfigFile));
    }
    for (const CommandResult& r : ApplyCommandLine(console_, options.argc, options.argv)) {
        if (!r.ok) engine.Log(LogLevel::Warning, r.output.c_str());
    }
    engine_ = &engine;
    rhi_ = rhi;
    options_ = options;
    frame_ = console_.Snapshot();
    engine.RegisterPostProcessPass(options.injectionPoint, "HBAO+");
    engine.Log(LogLevel::Info,
               ("HBAO+ " + std::to_string(descriptor_.versionMajor) + "." +
                std::to_string(descriptor_.versionMinor) + "." +
                std::to_string(descriptor_.versionPatch) + " started on " + RhiName(rhi))
                   .c_str());
    return core::Success();
}

void HBAOPlugin::ShutDown() {
    if (vulkan_ != nullptr) {
        vulkan_->Release();
        vulkan_ = nullptr;
    }
    vulkanFailed_ = false;
    if (engine_ != nullptr) engine_->Log(LogLevel::Info, "HBAO+ shut down");
    engine_ = nullptr;
}

void HBAOPlugin::BeginFrame() {
    frame_ = console_.Snapshot();
}

Result HBAOPlugin::RenderView(const VulkanView& view) {
    if (engine_ == nullptr) return core::Fail(Status::NullArgument, "the plugin is not started");
    const ViewSettings& settings = view.settings != nullptr ? *view.settings : frame_;
    if (!settings.enable || view.input.depthTexture.view == VK_NULL_HANDLE) return core::Success();
    if (vulkan_ == nullptr) {
        // Created on first use, then kept: size-dependent state lives inside the context.
        if (vulkanFailed_) return core::Fail(Status::VulkanCallFailed, "context creation failed");
        const VulkanDevice& d = *engine_->GetVulkanDevice();
        vk::ContextCreateInfo info;
        info.instance = d.instance;
        info.physicalDevice = d.physicalDevice;
        info.device = d.device;
        info.queueFamilyIndex = d.queueFamilyIndex;
        info.allocationCallbacks = d.allocationCallbacks;
        info.pipelineCache = d.pipelineCache;
        info.maxCallsInFlight = std::max(1u, d.framesInFlight * options_.maxViewsPerFrame);
        info.enableTimestamps = d.enableTimestamps;
        const Result r = vk::CreateContext(info, &vulkan_);
        if (!r) {
            vulkanFailed_ = true;
            engine_->Log(LogLevel::Error, (std::string("HBAO+: ") + r.detail).c_str());
            return r;
        }
    }
    vk::OutputData output = view.output;
    output.desc.renderMask = settings.debugView;
    const Result r = vulkan_->RenderAO(view.commandBuffer, view.input, settings.parameters, output);
    if (!r) {
        engine_->Log(LogLevel::Error,
                     (std::string("HBAO+: ") + StatusName(r.status) + ": " + r.detail).c_str());
    }
    return r;
}

Result HBAOPlugin::GetTimings(PassTimings* timings) {
    if (timings == nullptr) return core::Fail(Status::NullArgument, "timings is null");
    if (vulkan_ == nullptr) {
        *timings = PassTimings{};
        return core::Success();
    }
    return vulkan_->GetTimings(timings);
}

}  // namespace hbao::plugin

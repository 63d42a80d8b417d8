// Built against the installed package only: reads the installed descriptor and config, and starts
// the plugin on an engine that gives no device, which exercises the headers, the libraries and
// their dependencies as an engine gets them.
#include <hbao/HBAO.h>
#include <hbao/Vulkan.h>
#include <hbao_plugin/ConfigFile.h>
#include <hbao_plugin/HBAOPlugin.h>
#include <hbao_plugin/PluginDescriptor.h>

#include <cstdio>

namespace {

// The engine of the RHI the package's plugin starts on with the most backends linked: D3D12 where
// the package has it (the plugin then links hbao_d3d12), else Vulkan.
class DevicelessEngine : public hbao::plugin::EngineAdapter {
public:
    hbao::plugin::Rhi GetRhi() const override {
        return HBAO_CONSUMER_D3D12 ? hbao::plugin::Rhi::D3D12 : hbao::plugin::Rhi::Vulkan;
    }
    void RegisterPostProcessPass(hbao::plugin::InjectionPoint, const char*) override {}
    void Log(hbao::plugin::LogLevel, const char*) override {}
};

}  // namespace

int main() {
    hbao::plugin::PluginDescriptor descriptor;
    const auto r = hbao::plugin::LoadPluginDescriptor(HBAO_DATA_DIR "/plugin.json", &descriptor);
    if (!r.ok) {
        std::fprintf(stderr, "%s\n", r.message.c_str());
        return 1;
    }
    hbao::plugin::ConsoleRegistry registry;
    const auto report = hbao::plugin::LoadConfigFile(
        registry, HBAO_DATA_DIR "/Config/DefaultHBAO.ini", "SystemSettings");
    if (!report.Ok()) return 1;
    hbao::vk::Context* context = nullptr;
    const hbao::Result none = hbao::vk::CreateContext({}, &context);  // no device: refused
    DevicelessEngine engine;
    hbao::plugin::HBAOPlugin plugin;
    hbao::plugin::StartupOptions options;
    options.descriptorPath = HBAO_DATA_DIR "/plugin.json";
    options.configDirectory = HBAO_DATA_DIR "/Config";
    const hbao::plugin::StartupResult started = plugin.StartUp(engine, options);
    std::printf(
        "%s %u.%u.%u: %d settings, CreateContext without a device: %s; the plugin on %s "
        "without a device: %s (%s)\n",
        descriptor.name.c_str(), descriptor.versionMajor, descriptor.versionMinor,
        descriptor.versionPatch, report.applied, hbao::StatusName(none.status),
        hbao::plugin::RhiName(engine.GetRhi()), hbao::plugin::StartupStatusName(started.status),
        started.detail.c_str());
    return none.status == hbao::Status::NullArgument &&
                   started.status == hbao::plugin::StartupStatus::MissingEngineDevice
               ? 0
               : 1;
}

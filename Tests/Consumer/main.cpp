// Built against the installed package only: reads the installed descriptor and config, which
// exercises the headers, the libraries and their dependencies as an engine gets them.
#include <hbao/HBAO.h>
#include <hbao/Vulkan.h>
#include <hbao_plugin/ConfigFile.h>
#include <hbao_plugin/PluginDescriptor.h>

#include <cstdio>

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
    std::printf("%s %u.%u.%u: %d settings, CreateContext without a device: %s\n",
                descriptor.name.c_str(), descriptor.versionMajor, descriptor.versionMinor,
                descriptor.versionPatch, report.applied, hbao::StatusName(none.status));
    return none.status == hbao::Status::NullArgument ? 0 : 1;
}

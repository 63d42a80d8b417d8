// Which engines the plugin starts on, before any device is touched: the engine's RHI must be listed
// by a module of plugin.json for the platform the plugin runs on, and have a backend in this
// build. An engine that passes both and gives no device is refused next, naming the device.
#include <gtest/gtest.h>
#include <hbao_plugin/HBAOPlugin.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hbao::plugin {
namespace {

// An engine of any RHI that gives no device.
class DevicelessEngine : public EngineAdapter {
public:
    explicit DevicelessEngine(Rhi rhi) : rhi_(rhi) {}
    Rhi GetRhi() const override { return rhi_; }
    void RegisterPostProcessPass(InjectionPoint, const char*) override {}
    void Log(LogLevel, const char* message) override { log.push_back(message); }
    std::vector<std::string> log;

private:
    Rhi rhi_;
};

#ifdef _WIN32
constexpr const char* kThisPlatform = "Windows";
constexpr const char* kOtherPlatform = "Linux";
#else
constexpr const char* kThisPlatform = "Linux";
constexpr const char* kOtherPlatform = "Windows";
#endif

StartupResult StartWith(Rhi rhi, const std::string& descriptor,
                        std::vector<std::string>* log = nullptr) {
    DevicelessEngine engine(rhi);
    HBAOPlugin plugin;
    StartupOptions options;
    options.descriptorPath = descriptor;
    options.configDirectory = HBAO_CONFIG_DIR;
    const StartupResult r = plugin.StartUp(engine, options);
    EXPECT_FALSE(plugin.Started());
    if (log != nullptr) *log = engine.log;
    return r;
}

// plugin.json with its modules replaced by one of the given platform and RHIs, in a file of the
// test's own.
std::string DescriptorListing(const std::string& platform, const std::vector<std::string>& rhis,
                              const std::string& name) {
    std::ifstream in(HBAO_PLUGIN_DESCRIPTOR);
    nlohmann::json j = nlohmann::json::parse(in);
    j["modules"] = nlohmann::json::array({j["modules"][0]});
    j["modules"][0]["platforms"] = {platform};
    j["modules"][0]["rhis"] = rhis;
    const std::string path =
        (std::filesystem::temp_directory_path() / ("hbao_startup_" + name + ".json")).string();
    std::ofstream(path) << j.dump(2);
    return path;
}

TEST(PluginStartup, TheShippedDescriptorStartsWhatThisBuildRenders) {
    // Listed for this platform with a backend: refused only for the missing device.
    EXPECT_EQ(StartWith(Rhi::Vulkan, HBAO_PLUGIN_DESCRIPTOR).status,
              StartupStatus::MissingEngineDevice);
    EXPECT_EQ(StartWith(Rhi::OpenGL, HBAO_PLUGIN_DESCRIPTOR).status,
              StartupStatus::MissingEngineDevice);
    const StartupResult d3d12 = StartWith(Rhi::D3D12, HBAO_PLUGIN_DESCRIPTOR);
#if HBAO_TEST_PLUGIN_D3D12
    EXPECT_EQ(d3d12.status, StartupStatus::MissingEngineDevice) << d3d12.detail;
    EXPECT_NE(d3d12.detail.find("no D3D12 device"), std::string::npos) << d3d12.detail;
#else
    EXPECT_EQ(d3d12.status, StartupStatus::BackendNotBuilt) << d3d12.detail;
    EXPECT_NE(d3d12.detail.find("the D3D12 backend is not in this build"), std::string::npos)
        << d3d12.detail;
#endif
    // D3D11 is a Windows backend: plugin.json lists it for Windows only.
    std::vector<std::string> log;
    const StartupResult d3d11 = StartWith(Rhi::D3D11, HBAO_PLUGIN_DESCRIPTOR, &log);
    EXPECT_EQ(d3d11.status, StartupStatus::RhiNotListed);
    EXPECT_EQ(d3d11.detail, std::string("the engine renders with D3D11 on ") + kThisPlatform +
                                ", which no module of plugin.json lists");
    ASSERT_FALSE(log.empty());
    EXPECT_EQ(log.back(), "HBAO+ does not start: " + d3d11.detail);
}

TEST(PluginStartup, AnRhiListedForAnotherPlatformOnlyIsRefused) {
    const std::string elsewhere = DescriptorListing(kOtherPlatform, {"Vulkan"}, "elsewhere");
    const StartupResult r = StartWith(Rhi::Vulkan, elsewhere);
    EXPECT_EQ(r.status, StartupStatus::RhiNotListed);
    EXPECT_EQ(r.detail, std::string("the engine renders with Vulkan on ") + kThisPlatform +
                            ", which no module of plugin.json lists");
    // The same RHI listed here starts (as far as the missing device).
    const std::string here = DescriptorListing(kThisPlatform, {"Vulkan"}, "here");
    EXPECT_EQ(StartWith(Rhi::Vulkan, here).status, StartupStatus::MissingEngineDevice);
    std::filesystem::remove(elsewhere);
    std::filesystem::remove(here);
}

TEST(PluginStartup, AListedRhiWithoutABackendIsRefused) {
    const std::string path = DescriptorListing(kThisPlatform, {"D3D11"}, "d3d11");
    const StartupResult r = StartWith(Rhi::D3D11, path);
    EXPECT_EQ(r.status, StartupStatus::BackendNotBuilt);
    EXPECT_EQ(r.detail, "the D3D11 backend is not in this build");
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace hbao::plugin

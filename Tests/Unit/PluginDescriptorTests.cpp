// plugin.json: the real descriptor loads; every kind of broken one is refused naming the field.
#include <gtest/gtest.h>
#include <hbao/Version.h>
#include <hbao_plugin/PluginDescriptor.h>
#include <hbao_plugin/StartupStatus.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "TestFifo.h"

namespace hbao::plugin {
namespace {

using nlohmann::json;

json RealDescriptor() {
    std::ifstream in(HBAO_PLUGIN_DESCRIPTOR);
    return json::parse(in);
}

TEST(PluginDescriptor, TheShippedDescriptorLoads) {
    PluginDescriptor d;
    const DescriptorResult r = LoadPluginDescriptor(HBAO_PLUGIN_DESCRIPTOR, &d);
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_EQ(d.name, "HBAOPlus");
    EXPECT_EQ(d.versionMajor, GetLibraryVersion().major);
    EXPECT_EQ(d.versionMinor, GetLibraryVersion().minor);
    // Each platform and RHI it lists is one the plugin's tests run on: Linux Vulkan
    // (PluginLifecycle.*), Linux OpenGL (GLPlugin.*), Linux D3D12 (D3D12Plugin.* on vkd3d),
    // Windows D3D12 (the same D3D12Plugin.* in WindowsD3D12.ContextTestsUnderWine) and Windows
    // D3D11 (D3D11Plugin.* in WindowsD3D11.ContextTestsUnderWine).
    std::set<std::string> listed;
    for (const PluginModule& m : d.modules) {
        EXPECT_EQ(m.name, "HBAOPlus");
        for (const std::string& platform : m.platforms)
            for (const std::string& rhi : m.rhis)
                listed.insert(platform + " " + rhi);
    }
    EXPECT_EQ(listed, (std::set<std::string>{"Linux Vulkan", "Linux OpenGL", "Linux D3D12",
                                             "Windows D3D11", "Windows D3D12"}));
    EXPECT_EQ(d.consoleVariablePrefix, "r.HBAO.");
    EXPECT_FALSE(d.thirdParty.empty());
}

struct Broken {
    const char* name;
    std::function<void(json&)> mutate;
    const char* message;
};

class BrokenDescriptor : public ::testing::TestWithParam<Broken> {};

void PrintTo(const Broken& b, std::ostream* os) {
    *os << b.name;
}

TEST_P(BrokenDescriptor, IsRefusedNamingTheField) {
    json j = RealDescriptor();
    GetParam().mutate(j);
    PluginDescriptor d;
    const DescriptorResult r = ParsePluginDescriptor(j.dump(), "plugin.json", &d);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.message.find(GetParam().message), std::string::npos) << r.message;
}

INSTANTIATE_TEST_SUITE_P(
    EveryRule, BrokenDescriptor,
    ::testing::Values(
        Broken{"MissingName", [](json& j) { j.erase("name"); }, "plugin.json: name: is missing"},
        Broken{"BadName", [](json& j) { j["name"] = "HBAO Plus"; }, "name: 'HBAO Plus' must be"},
        Broken{"SchemaTwo", [](json& j) { j["schemaVersion"] = 2; }, "schemaVersion: must be 1"},
        Broken{"VersionNotSemver", [](json& j) { j["version"] = "1.0"; },
               "version: '1.0' is not MAJOR.MINOR.PATCH"},
        Broken{"VersionLeadingZero", [](json& j) { j["version"] = "00.1.0"; },
               "version: '00.1.0' is not MAJOR.MINOR.PATCH"},
        Broken{"VersionIncompatible", [](json& j) { j["version"] = "9.0.0"; },
               "version: 9.0.0 is not served by library"},
        Broken{"VersionCodeZero", [](json& j) { j["versionCode"] = 0; },
               "versionCode: must be an integer >= 1"},
        Broken{"VersionCodeString", [](json& j) { j["versionCode"] = "1"; }, "versionCode"},
        Broken{"NoModules", [](json& j) { j["modules"] = json::array(); },
               "modules: must be a non-empty array"},
        Broken{"UnknownRhi", [](json& j) { j["modules"][0]["rhis"][1] = "Metal"; },
               "modules[0].rhis[1]: 'Metal' is not one of D3D11, D3D12, OpenGL, Vulkan"},
        Broken{"DuplicateRhi", [](json& j) { j["modules"][0]["rhis"][1] = "Vulkan"; },
               "is listed twice"},
        Broken{"BadPhase", [](json& j) { j["modules"][0]["loadingPhase"] = "Whenever"; },
               "modules[0].loadingPhase: 'Whenever' is not one of"},
        Broken{"BadModuleType", [](json& j) { j["modules"][0]["type"] = 3; },
               "modules[0].type: must be a string"},
        Broken{"NoPlatforms", [](json& j) { j["modules"][0]["platforms"] = json::array(); },
               "modules[0].platforms: must not be empty"},
        Broken{"ExtraField", [](json& j) { j["colour"] = "blue"; },
               "colour: is not a descriptor field"},
        Broken{"WrongPrefix", [](json& j) { j["consoleVariablePrefix"] = "r.AO."; },
               "consoleVariablePrefix: 'r.AO.'"},
        Broken{"ThirdPartyMissingLicence", [](json& j) { j["thirdParty"][0].erase("license"); },
               "thirdParty[0].license: is missing"},
        Broken{"RootNotObject", [](json& j) { j = json::array(); }, "(root): must be an object"}),
    [](const auto& testInfo) { return std::string(testInfo.param.name); });

TEST(PluginDescriptor, MalformedJsonAndMissingFilesAreRefused) {
    PluginDescriptor d;
    DescriptorResult r = ParsePluginDescriptor("{\"name\": ", "broken.json", &d);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.message.rfind("broken.json:1:10: not valid JSON: ", 0), 0u) << r.message;
    EXPECT_NE(r.message.find("unexpected end of input"), std::string::npos) << r.message;
    // The line and column of the character the parser stopped at: the second comma.
    r = ParsePluginDescriptor("{\n  \"name\": \"HBAO\",\n  \"version\": 1,,\n}\n", "broken.json",
                              &d);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.message.rfind("broken.json:3:16: not valid JSON: ", 0), 0u) << r.message;
    EXPECT_NE(r.message.find("unexpected ','"), std::string::npos) << r.message;
    r = LoadPluginDescriptor("/nonexistent/plugin.json", &d);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.message, "/nonexistent/plugin.json: cannot be opened: no such file");
}

// A number no double holds is refused like any other JSON error, though nlohmann/json reports it
// with an exception of another kind (out_of_range, not parse_error) and no position.
TEST(PluginDescriptor, ANumberPastTheRangeOfADoubleIsRefused) {
    PluginDescriptor d;
    d.name = "untouched";
    const DescriptorResult r =
        ParsePluginDescriptor("{\"schemaVersion\": 1, \"versionCode\": 1e400}", "huge.json", &d);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.message, "huge.json: not valid JSON: number overflow parsing '1e400'");
    EXPECT_EQ(d.name, "untouched");
}

// Only a regular file is read: a FIFO would block start-up until something wrote to it, and a
// folder would read as nothing.
TEST(PluginDescriptor, OnlyARegularFileIsRead) {
    PluginDescriptor d;
    const std::string folder = std::filesystem::temp_directory_path().string();
    DescriptorResult r = LoadPluginDescriptor(folder, &d);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.message, folder + ": is not a regular file (a folder)");

    const testing::TestFifo fifo("hbao_descriptor_test.fifo");
    ASSERT_TRUE(fifo.made());
    EXPECT_TRUE(fifo.ReturnsWithoutAWriter([&] { r = LoadPluginDescriptor(fifo.path(), &d); }))
        << "LoadPluginDescriptor waited for a writer on a FIFO";
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.message, fifo.path() + ": is not a regular file (a FIFO)");
}

// A broken descriptor is the plugin's refusal, not a library status: it has its own code, name and
// message.
TEST(StartupStatus, EveryCodeHasADistinctNameAndAMessage) {
    std::set<std::string> names;
    for (int32_t i = 0; i < static_cast<int32_t>(StartupStatus::Count); ++i) {
        const auto s = static_cast<StartupStatus>(i);
        EXPECT_TRUE(names.insert(StartupStatusName(s)).second) << StartupStatusName(s);
        EXPECT_EQ(std::string(StartupStatusMessage(s)).back(), '.') << "a whole sentence";
    }
    EXPECT_STREQ(StartupStatusName(static_cast<StartupStatus>(-1)), "UnknownStartupStatus");
    EXPECT_STREQ(StartupStatusName(StartupStatus::Count), "UnknownStartupStatus");
    EXPECT_STREQ(StartupStatusName(StartupStatus::InvalidPluginDescriptor),
                 "InvalidPluginDescriptor");
    EXPECT_STREQ(StartupStatusMessage(StartupStatus::InvalidPluginDescriptor),
                 "plugin.json is malformed or names a version the library does not serve.");
    EXPECT_TRUE(StartupResult{}.Ok());
    EXPECT_FALSE((StartupResult{StartupStatus::AlreadyStarted, "started"}));
}

}  // namespace
}  // namespace hbao::plugin

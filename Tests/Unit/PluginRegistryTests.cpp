// The console-variable registry and its command parser: priorities, commands, command line, and
// snapshots taken while another thread sets.
#include <gtest/gtest.h>
#include <hbao/HBAO.h>
#include <hbao_plugin/ConfigFile.h>
#include <hbao_plugin/ConsoleCommands.h>
#include <hbao_plugin/ConsoleRegistry.h>

#include <atomic>
#include <set>
#include <string>
#include <thread>
#include <utility>

namespace hbao::plugin {
namespace {

bool Contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

void AddPresets(ConsoleRegistry& registry) {
    registry.DefinePreset(
        "Low", {{"r.HBAO.StepCount", "4"}, {"r.HBAO.BlurRadius", "2"}, {"r.HBAO.Radius", "0.5"}});
    registry.DefinePreset("High", {{"r.HBAO.StepCount", "8"}, {"r.HBAO.BlurRadius", "4"}});
}

TEST(ConsoleRegistry, ALowerSourceNeverOverridesAHigherOne) {
    ConsoleRegistry registry;
    AddPresets(registry);
    EXPECT_TRUE(registry.Set("r.HBAO.Radius", "2", SetBy::ConfigFile).ok);
    EXPECT_EQ(registry.WhoSet("r.HBAO.Radius"), SetBy::ConfigFile);
    // The preset's radius does not replace the config file's; its other values apply.
    ASSERT_TRUE(registry.Set("r.HBAO.Quality", "Low", SetBy::ConfigFile).ok);
    EXPECT_EQ(registry.Snapshot().parameters.radius, 2.0f);
    EXPECT_EQ(registry.Snapshot().parameters.blur.radius, BlurRadius::Two);
    EXPECT_EQ(registry.WhoSet("r.HBAO.BlurRadius"), SetBy::Preset);

    EXPECT_TRUE(registry.Set("r.HBAO.Radius", "3", SetBy::CommandLine).ok);
    const SetResult refused = registry.Set("r.HBAO.Radius", "5", SetBy::ConfigFile);
    EXPECT_FALSE(refused.ok);
    EXPECT_TRUE(Contains(refused.message, "set by command line")) << refused.message;
    EXPECT_TRUE(Contains(refused.message, "kept 3")) << refused.message;
    EXPECT_TRUE(registry.Set("r.HBAO.Radius", "4", SetBy::Console).ok);
    EXPECT_FALSE(registry.Set("r.HBAO.Radius", "6", SetBy::CommandLine).ok);
    EXPECT_EQ(registry.Snapshot().parameters.radius, 4.0f);
    EXPECT_TRUE(registry.Set("r.HBAO.Radius", "4.5", SetBy::Console).ok) << "equal may replace";

    const uint64_t before = registry.Generation();
    registry.ResetToDefaults();
    EXPECT_GT(registry.Generation(), before);
    EXPECT_EQ(registry.Snapshot().parameters.radius, 1.0f);
    EXPECT_EQ(registry.WhoSet("r.HBAO.Radius"), SetBy::Default);
    EXPECT_TRUE(registry.Set("r.HBAO.Radius", "2", SetBy::Preset).ok);
}

TEST(ConsoleRegistry, UnknownPresetsAndNamesAreRefused) {
    ConsoleRegistry registry;
    AddPresets(registry);
    SetResult r = registry.Set("r.HBAO.Quality", "Epic", SetBy::Console);
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(Contains(r.message, "no preset 'Epic'; known: High, Low")) << r.message;
    r = registry.Set("r.HBAO.Nope", "1", SetBy::Console);
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(Contains(r.message, "unknown console variable 'r.HBAO.Nope'"));
    const uint64_t generation = registry.Generation();
    EXPECT_FALSE(registry.Set("r.HBAO.Bias", "abc", SetBy::Console).ok);
    EXPECT_EQ(registry.Generation(), generation) << "a refused set changes nothing";
}

TEST(ConsoleCommands, SetPrintHelpListResetAndPreset) {
    ConsoleRegistry registry;
    AddPresets(registry);
    CommandResult r = ExecuteCommand(registry, "r.HBAO.Radius 2", SetBy::Console);
    EXPECT_TRUE(r.ok) << r.output;
    EXPECT_EQ(registry.Snapshot().parameters.radius, 2.0f);
    r = ExecuteCommand(registry, "  r.HBAO.Radius  ", SetBy::Console);
    EXPECT_TRUE(Contains(r.output, "r.HBAO.Radius = 2 ((0, inf); set by console): AO radius"))
        << r.output;
    r = ExecuteCommand(registry, "r.HBAO.Bias ?", SetBy::Console);
    EXPECT_TRUE(Contains(r.output, "Ignores samples at grazing angles")) << r.output;
    EXPECT_TRUE(Contains(r.output, "Accepts [0, 0.5]")) << r.output;
    r = ExecuteCommand(registry, "r.HBAO.Bias=0.2", SetBy::ConfigFile);
    EXPECT_TRUE(r.ok);
    r = ExecuteCommand(registry, "r.HBAO.Bias = 0.25", SetBy::ConfigFile);
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(registry.Snapshot().parameters.bias, 0.25f);
    r = ExecuteCommand(registry, "r.HBAO.Bias 0.9", SetBy::Console);
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(Contains(r.output, "[0, 0.5]")) << r.output;
    r = ExecuteCommand(registry, "r.HBAO.List", SetBy::Console);
    for (const ConsoleVariable& v : ConsoleVariables())
        EXPECT_TRUE(Contains(r.output, v.name));
    EXPECT_TRUE(Contains(r.output, "r.HBAO.Quality = Custom"));
    r = ExecuteCommand(registry, "r.HBAO.Quality High", SetBy::Console);
    EXPECT_TRUE(r.ok) << r.output;
    EXPECT_EQ(registry.Snapshot().parameters.stepCount, StepCount::Eight);
    EXPECT_TRUE(Contains(ExecuteCommand(registry, "r.HBAO.Quality", SetBy::Console).output,
                         "r.HBAO.Quality = High"));
    r = ExecuteCommand(registry, "r.HBAO.Reset", SetBy::Console);
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(registry.Snapshot().parameters.radius, 1.0f);
    EXPECT_TRUE(ExecuteCommand(registry, "; a comment", SetBy::Console).ok);
    EXPECT_TRUE(ExecuteCommand(registry, "", SetBy::Console).ok);
    r = ExecuteCommand(registry, "r.HBAO.Raduis 2", SetBy::Console);
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(Contains(r.output, "unknown command or console variable 'r.HBAO.Raduis'"));
}

TEST(ConsoleCommands, CommandLineOverrides) {
    ConsoleRegistry registry;
    const char* argv[] = {
        "engine", "-windowed", "-cvar", "r.HBAO.Radius=2.5", "-cvar=r.HBAO.Blur=0",
        "-map",   "courtyard", "-cvar"};
    const auto results = ApplyCommandLine(registry, 8, argv);
    ASSERT_EQ(results.size(), 3u);
    EXPECT_TRUE(results[0].ok) << results[0].output;
    EXPECT_TRUE(results[1].ok) << results[1].output;
    EXPECT_FALSE(results[2].ok);
    EXPECT_TRUE(Contains(results[2].output, "-cvar needs NAME=VALUE"));
    const ViewSettings s = registry.Snapshot();
    EXPECT_EQ(s.parameters.radius, 2.5f);
    EXPECT_FALSE(s.parameters.blur.enable);
    EXPECT_EQ(registry.WhoSet("r.HBAO.Radius"), SetBy::CommandLine);
    EXPECT_FALSE(registry.Set("r.HBAO.Radius", "1", SetBy::ConfigFile).ok);
}

// A feature and the value it needs may come in either order from the command line; a feature
// left without it is turned off at the end, naming both variables, instead of failing every
// frame with the name of a field of Parameters.
TEST(ConsoleCommands, AFeatureWithoutItsValueIsTurnedOffNamingBoth) {
    ConsoleRegistry registry;
    const char* argv[] = {"engine",
                          "-cvar",
                          "r.HBAO.ForegroundAO=1",
                          "-cvar",
                          "r.HBAO.ForegroundAO.ViewDepth=5",
                          "-cvar",
                          "r.HBAO.DepthThreshold=1"};
    const auto results = ApplyCommandLine(registry, 7, argv);
    ASSERT_EQ(results.size(), 4u);
    for (int i = 0; i < 3; ++i)
        EXPECT_TRUE(results[i].ok) << results[i].output;
    EXPECT_FALSE(results[3].ok);
    EXPECT_EQ(results[3].output,
              "-cvar: r.HBAO.DepthThreshold is on, so r.HBAO.DepthThreshold.MaxViewDepth must be "
              "> 0; it is 0; r.HBAO.DepthThreshold is turned off");
    const ViewSettings s = registry.Snapshot();
    EXPECT_FALSE(s.parameters.depthThreshold.enable);
    EXPECT_TRUE(s.parameters.foregroundAO.enable) << "the switch set before its value stays on";
    EXPECT_EQ(s.parameters.foregroundAO.foregroundViewDepth, 5.0f);
    EXPECT_TRUE(ValidateParameters(s.parameters).Ok());
}

// A preset is one change: from the console, one that would leave a feature without its value is
// refused whole, nothing of it kept (found by the console fuzzer: it was applied, then reported
// as refused); from the command line it applies and the end of the command line settles it.
TEST(ConsoleRegistry, APresetThatBreaksACombinationIsRefusedWholeAtTheConsole) {
    ConsoleRegistry registry;
    registry.DefinePreset("Broken", {{"r.HBAO.StepCount", "8"}, {"r.HBAO.ForegroundAO", "1"}});
    const ViewSettings before = registry.Snapshot();
    const uint64_t generation = registry.Generation();
    const SetResult r = registry.Set("r.HBAO.Quality", "Broken", SetBy::Console);
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(Contains(r.message,
                         "preset 'Broken' is refused: r.HBAO.ForegroundAO is on, so "
                         "r.HBAO.ForegroundAO.ViewDepth must be > 0"))
        << r.message;
    EXPECT_EQ(registry.Generation(), generation);
    const ViewSettings after = registry.Snapshot();
    EXPECT_EQ(after.parameters.stepCount, before.parameters.stepCount) << "nothing of it kept";
    EXPECT_FALSE(after.parameters.foregroundAO.enable);

    const char* argv[] = {"engine", "-cvar", "r.HBAO.Quality=Broken", "-cvar",
                          "r.HBAO.ForegroundAO.ViewDepth=5"};
    const auto results = ApplyCommandLine(registry, 5, argv);
    for (const CommandResult& c : results)
        EXPECT_TRUE(c.ok) << c.output;
    const ViewSettings s = registry.Snapshot();
    EXPECT_EQ(s.parameters.stepCount, StepCount::Eight);
    EXPECT_TRUE(s.parameters.foregroundAO.enable);
    EXPECT_EQ(s.parameters.foregroundAO.foregroundViewDepth, 5.0f);
}

// An override with no value is refused naming the variable, as the same empty value in an ini
// file is; the variable keeps its value.
TEST(ConsoleCommands, ACommandLineOverrideWithoutAValueIsRefused) {
    ConsoleRegistry registry;
    AddPresets(registry);
    const char* argv[] = {
        "engine",      "-cvar", "r.HBAO.Radius=",  "-cvar=r.HBAO.Bias = ",    "--cvar",
        "r.HBAO.Blur", "-cvar", "r.HBAO.Quality=", "-cvar=r.HBAO.StepCount=8"};
    const auto results = ApplyCommandLine(registry, 9, argv);
    ASSERT_EQ(results.size(), 5u);
    const char* names[] = {"r.HBAO.Radius", "r.HBAO.Bias", "r.HBAO.Blur", "r.HBAO.Quality"};
    for (int i = 0; i < 4; ++i) {
        EXPECT_FALSE(results[i].ok) << names[i] << ": " << results[i].output;
        EXPECT_TRUE(Contains(results[i].output, names[i])) << results[i].output;
    }
    EXPECT_TRUE(results[4].ok) << results[4].output;
    // The refusal is the one a config file's empty value gets.
    ConsoleRegistry fromFile;
    EXPECT_TRUE(
        Contains(results[0].output, fromFile.Set("r.HBAO.Radius", "", SetBy::ConfigFile).message))
        << results[0].output;
    const ViewSettings s = registry.Snapshot();
    EXPECT_EQ(s.parameters.radius, ViewSettings{}.parameters.radius);
    EXPECT_EQ(registry.WhoSet("r.HBAO.Radius"), SetBy::Default);
    EXPECT_EQ(s.parameters.stepCount, StepCount::Eight);
}

// r.HBAO.Quality reads Custom until a preset is applied; what it reads back can be set again.
// Custom applies no values: every variable keeps the value it has.
TEST(ConsoleRegistry, QualityAcceptsWhatItReadsBack) {
    ConsoleRegistry registry;
    AddPresets(registry);
    const auto current = [&] {
        const std::string d = registry.Describe("r.HBAO.Quality");
        const std::string head = "r.HBAO.Quality = ";
        EXPECT_EQ(d.rfind(head, 0), 0u) << d;
        return d.substr(head.size(), d.find(' ', head.size()) - head.size());
    };
    EXPECT_EQ(current(), "Custom");
    SetResult r = registry.Set("r.HBAO.Quality", current(), SetBy::Console);
    EXPECT_TRUE(r.ok) << r.message;
    CommandResult c = ExecuteCommand(registry, "r.HBAO.Quality High", SetBy::Console);
    ASSERT_TRUE(c.ok) << c.output;
    EXPECT_EQ(current(), "High");
    EXPECT_TRUE(registry.Set("r.HBAO.Quality", current(), SetBy::Console).ok);
    const ViewSettings high = registry.Snapshot();
    c = ExecuteCommand(registry, "r.HBAO.Quality custom", SetBy::Console);
    ASSERT_TRUE(c.ok) << c.output;
    EXPECT_EQ(current(), "Custom");
    EXPECT_EQ(registry.Snapshot().parameters.stepCount, high.parameters.stepCount)
        << "Custom keeps the values";
    EXPECT_EQ(registry.WhoSet("r.HBAO.Quality"), SetBy::Console);
    r = registry.Set("r.HBAO.Quality", "Custom", SetBy::ConfigFile);
    EXPECT_FALSE(r.ok) << "Custom keeps the priorities of the sources";
    r = registry.Set("r.HBAO.Quality", "Epic", SetBy::Console);
    EXPECT_TRUE(Contains(r.message, "known: High, Low, Custom")) << r.message;
}

// One thread flips two variables together while another takes snapshots: every snapshot shows a
// pair that was set together, never half of a change.
TEST(ConsoleRegistry, SnapshotsAreConsistentUnderConcurrentSets) {
    ConsoleRegistry registry;
    std::atomic<bool> done{false};
    std::thread writer([&] {
        for (int i = 0; i < 2000; ++i) {
            const bool high = i % 2 == 0;
            registry.SetAll(
                {{"r.HBAO.StepCount", high ? "8" : "4"}, {"r.HBAO.BlurRadius", high ? "4" : "2"}},
                SetBy::Console);
        }
        done = true;
    });
    std::set<std::pair<int, int>> seen;
    int snapshots = 0;
    while (!done || snapshots < 100) {
        const ViewSettings s = registry.Snapshot();
        seen.insert(
            {static_cast<int>(s.parameters.stepCount), static_cast<int>(s.parameters.blur.radius)});
        ++snapshots;
    }
    writer.join();
    for (const auto& pair : seen) {
        EXPECT_TRUE(pair == std::pair(8, 4) || pair == std::pair(4, 2) || pair == std::pair(4, 4))
            << pair.first << "/" << pair.second;
    }
    EXPECT_EQ(registry.Snapshot().parameters.stepCount, StepCount::Four);
}

}  // namespace
}  // namespace hbao::plugin

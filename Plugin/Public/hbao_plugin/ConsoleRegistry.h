// The live values of the r.HBAO.* console variables, with who set each one. Sources have a
// priority (default < quality preset < config file < command line < console): a source never
// overrides a value set by a higher one. Every method is thread-safe; the renderer takes one
// Snapshot() per frame, so a frame never sees half of a change (a preset, a config file) that
// another thread is making.
#pragma once

#include <hbao_plugin/ConsoleVariables.h>
#include <hbao_plugin/ViewSettings.h>

#include <map>
#include <mutex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hbao::plugin {

enum class SetBy : uint8_t { Default, Preset, ConfigFile, CommandLine, Console };
const char* SetByName(SetBy source);

// A quality preset: the variables it sets, in order.
using QualityPreset = std::vector<std::pair<std::string, std::string>>;

class ConsoleRegistry {
public:
    ConsoleRegistry();

    // Sets one variable, or refuses (old value kept) with a message: unknown name, bad value, or
    // a value set by a higher-priority source; from the console, also a value that disagrees
    // with another variable (FindCombinationProblem). "r.HBAO.Quality NAME" applies a preset;
    // "r.HBAO.Quality Custom", what it reads while no preset is applied, applies none and keeps
    // every value (unless the presets file defines a preset named Custom).
    SetResult Set(std::string_view name, std::string_view value, SetBy source);
    // Sets several at once, atomically with respect to Snapshot(); stops at the first refusal
    // and keeps what was set before it, then settles the combination (SettleCombinations).
    SetResult SetAll(const std::vector<std::pair<std::string, std::string>>& values, SetBy source);

    // Where a change from a config file or the command line is complete: turns off each
    // feature that the values leave with a field it refuses (FindCombinationProblem), so that no
    // frame fails on them, and says which and why. A console set refuses such a value at once.
    std::vector<std::string> SettleCombinations();

    // Presets known to r.HBAO.Quality (from Config/HBAOQualityPresets.ini).
    void DefinePreset(const std::string& name, QualityPreset preset);
    std::vector<std::string> PresetNames() const;

    ViewSettings Snapshot() const;
    uint64_t Generation() const;  // grows on every change: a cheap "anything new?" check

    // "r.HBAO.Radius = 1 (range (0, inf), set by default): AO radius in metres."
    std::string Describe(std::string_view name) const;
    std::vector<std::string> DescribeAll() const;
    SetBy WhoSet(std::string_view name) const;

    // Back to the defaults, every variable marked as set by default.
    void ResetToDefaults();

private:
    SetResult SetLocked(std::string_view name, std::string_view value, SetBy source,
                        bool checkCombination);
    SetResult ApplyPresetLocked(std::string_view preset, SetBy source);
    std::vector<std::string> SettleCombinationsLocked();

    mutable std::mutex mutex_;
    ViewSettings settings_;
    std::map<std::string, SetBy> setBy_;  // by canonical name; absent: default
    std::map<std::string, QualityPreset> presets_;
    std::string quality_ = "Custom";
    SetBy qualitySetBy_ = SetBy::Default;
    uint64_t generation_ = 0;
};

}  // namespace hbao::plugin

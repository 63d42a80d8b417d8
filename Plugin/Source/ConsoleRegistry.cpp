#include <hbao_plugin/ConsoleRegistry.h>

#include <algorithm>
#include <cctype>
#include <optional>

namespace hbao::plugin {
namespace {

constexpr std::string_view kQuality = "r.HBAO.Quality";
// What r.HBAO.Quality reads while no preset is applied. Setting it is accepted, so that what the
// variable reads back can be set again (a saved setting, a console user copying it); it applies
// no values. A presets file may still define a preset of that name, which then applies.
constexpr std::string_view kCustomQuality = "Custom";

}  // namespace

const char* SetByName(SetBy source) {
    switch (source) {
        case SetBy::Default:
            return "default";
        case SetBy::Preset:
            return "quality preset";
        case SetBy::ConfigFile:
            return "config file";
        case SetBy::CommandLine:
            return "command line";
        case SetBy::Console:
            return "console";
    }
    return "unknown";
}

ConsoleRegistry::ConsoleRegistry() = default;

SetResult ConsoleRegistry::Set(std::string_view name, std::string_view value, SetBy source) {
    std::lock_guard<std::mutex> lock(mutex_);
    return SetLocked(name, value, source, source == SetBy::Console);
}

SetResult ConsoleRegistry::SetAll(const std::vector<std::pair<std::string, std::string>>& values,
                                  SetBy source) {
    std::lock_guard<std::mutex> lock(mutex_);
    SetResult result;
    for (const auto& [name, value] : values) {
        result = SetLocked(name, value, source, /*checkCombination=*/false);
        if (!result.ok) break;
    }
    for (const std::string& m : SettleCombinationsLocked())
        result = {false, result.ok ? m : result.message + "; " + m};
    return result;
}

SetResult ConsoleRegistry::SetLocked(std::string_view name, std::string_view value, SetBy source,
                                     bool checkCombination) {
    if (EqualsIgnoringCase(name, kQuality)) return ApplyPresetLocked(value, source);
    const ConsoleVariable* variable = FindConsoleVariable(name);
    if (variable == nullptr) {
        return {false, "unknown console variable '" + std::string(name) + "'"};
    }
    const auto it = setBy_.find(variable->name);
    const SetBy current = it == setBy_.end() ? SetBy::Default : it->second;
    if (source < current) {
        return {false, std::string(variable->name) + " was set by " + SetByName(current) + "; a " +
                           SetByName(source) + " cannot override it (kept " +
                           FormatValue(*variable, settings_) + ")"};
    }
    const ViewSettings before = settings_;
    SetResult r = SetConsoleVariable(settings_, variable->name, value);
    if (!r.ok) return r;
    // A console set is a change complete in itself; the other sources check once they are done
    // (SettleCombinations), so that their lines may come in any order.
    if (checkCombination) {
        if (const std::optional<CombinationProblem> problem = FindCombinationProblem(settings_)) {
            settings_ = before;
            return {false, std::string(variable->name) + ": '" + std::string(value) +
                               "' is refused: " + problem->message + "; kept " +
                               FormatValue(*variable, settings_)};
        }
    }
    setBy_[variable->name] = source;
    ++generation_;
    return {};
}

std::vector<std::string> ConsoleRegistry::SettleCombinations() {
    std::lock_guard<std::mutex> lock(mutex_);
    return SettleCombinationsLocked();
}

std::vector<std::string> ConsoleRegistry::SettleCombinationsLocked() {
    std::vector<std::string> messages;
    // Each pass turns one feature off, so there are at most as many passes as switches.
    for (uint32_t pass = 0; pass <= kParameterCount; ++pass) {
        const std::optional<CombinationProblem> problem = FindCombinationProblem(settings_);
        if (!problem) break;
        if (problem->feature == nullptr) {
            // No switch to blame: nothing a variable accepts leads here, so the defaults are the
            // one state known to be valid.
            messages.push_back(problem->message + "; every r.HBAO variable is back at its default");
            settings_ = ViewSettings{};
            setBy_.clear();
            ++generation_;
            break;
        }
        problem->feature->set(settings_, 0.0);
        messages.push_back(problem->message + "; " + problem->feature->name + " is turned off");
        ++generation_;
    }
    return messages;
}

SetResult ConsoleRegistry::ApplyPresetLocked(std::string_view preset, SetBy source) {
    const auto it = std::find_if(presets_.begin(), presets_.end(), [&](const auto& p) {
        return EqualsIgnoringCase(p.first, preset);
    });
    const bool custom = it == presets_.end() && EqualsIgnoringCase(preset, kCustomQuality);
    if (it == presets_.end() && !custom) {
        std::string known;
        for (const auto& p : presets_)
            known += p.first + ", ";
        return {false, std::string(kQuality) + ": no preset '" + std::string(preset) +
                           "'; known: " + known + std::string(kCustomQuality)};
    }
    if (source < qualitySetBy_) {
        return {false, std::string(kQuality) + " was set by " + SetByName(qualitySetBy_) + "; a " +
                           SetByName(source) + " cannot override it"};
    }
    if (custom) {
        quality_ = kCustomQuality;
        qualitySetBy_ = source;
        ++generation_;
        return {};
    }
    // A preset's values count as set by a preset: whatever a config file, the command line or
    // the console set stays. From the console the preset is one change, refused whole (nothing
    // kept) where it leaves a feature without the value it needs; the other sources settle once
    // they are done, like their single values.
    const ViewSettings before = settings_;
    const std::map<std::string, SetBy> setByBefore = setBy_;
    for (const auto& [name, value] : it->second) {
        const ConsoleVariable* variable = FindConsoleVariable(name);
        if (variable == nullptr) continue;
        const auto at = setBy_.find(variable->name);
        if (at != setBy_.end() && at->second > SetBy::Preset) continue;
        if (SetConsoleVariable(settings_, variable->name, value).ok) {
            setBy_[variable->name] = SetBy::Preset;
        }
    }
    if (source == SetBy::Console) {
        if (const std::optional<CombinationProblem> problem = FindCombinationProblem(settings_)) {
            settings_ = before;
            setBy_ = setByBefore;
            return {false, std::string(kQuality) + ": preset '" + it->first +
                               "' is refused: " + problem->message + "; kept " + quality_};
        }
    }
    quality_ = it->first;
    qualitySetBy_ = source;
    ++generation_;
    return {};
}

void ConsoleRegistry::DefinePreset(const std::string& name, QualityPreset preset) {
    std::lock_guard<std::mutex> lock(mutex_);
    presets_[name] = std::move(preset);
}

std::vector<std::string> ConsoleRegistry::PresetNames() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::string> names;
    for (const auto& p : presets_)
        names.push_back(p.first);
    return names;
}

ViewSettings ConsoleRegistry::Snapshot() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return settings_;
}

uint64_t ConsoleRegistry::Generation() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return generation_;
}

SetBy ConsoleRegistry::WhoSet(std::string_view name) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (EqualsIgnoringCase(name, kQuality)) return qualitySetBy_;
    const ConsoleVariable* variable = FindConsoleVariable(name);
    if (variable == nullptr) return SetBy::Default;
    const auto it = setBy_.find(variable->name);
    return it == setBy_.end() ? SetBy::Default : it->second;
}

std::string ConsoleRegistry::Describe(std::string_view name) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (EqualsIgnoringCase(name, kQuality)) {
        std::string known;
        for (const auto& p : presets_)
            known += p.first + ", ";
        return std::string(kQuality) + " = " + quality_ + " (one of " + known +
               std::string(kCustomQuality) + "; set by " + SetByName(qualitySetBy_) +
               "): applies a quality preset.";
    }
    const ConsoleVariable* v = FindConsoleVariable(name);
    if (v == nullptr) return "unknown console variable '" + std::string(name) + "'";
    const auto it = setBy_.find(v->name);
    return std::string(v->name) + " = " + FormatValue(*v, settings_) + " (" + AcceptedValues(*v) +
           "; set by " + SetByName(it == setBy_.end() ? SetBy::Default : it->second) +
           "): " + v->help;
}

std::vector<std::string> ConsoleRegistry::DescribeAll() const {
    std::vector<std::string> lines;
    for (const ConsoleVariable& v : ConsoleVariables())
        lines.push_back(Describe(v.name));
    lines.push_back(Describe(kQuality));
    return lines;
}

void ConsoleRegistry::ResetToDefaults() {
    std::lock_guard<std::mutex> lock(mutex_);
    settings_ = ViewSettings{};
    setBy_.clear();
    quality_ = kCustomQuality;
    qualitySetBy_ = SetBy::Default;
    ++generation_;
}

}  // namespace hbao::plugin

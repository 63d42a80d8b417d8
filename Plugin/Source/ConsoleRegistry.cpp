#include <hbao_plugin/ConsoleRegistry.h>

#include <algorithm>
#include <cctype>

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
    return SetLocked(name, value, source);
}

SetResult ConsoleRegistry::SetAll(const std::vector<std::pair<std::string, std::string>>& values,
                                  SetBy source) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [name, value] : values) {
        SetResult r = SetLocked(name, value, source);
        if (!r.ok) return r;
    }
    return {};
}

SetResult ConsoleRegistry::SetLocked(std::string_view name, std::string_view value, SetBy source) {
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
    SetResult r = SetConsoleVariable(settings_, variable->name, value);
    if (!r.ok) return r;
    setBy_[variable->name] = source;
    ++generation_;
    return {};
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
    // the console set stays.
    for (const auto& [name, value] : it->second) {
        const ConsoleVariable* variable = FindConsoleVariable(name);
        if (variable == nullptr) continue;
        const auto at = setBy_.find(variable->name);
        if (at != setBy_.end() && at->second > SetBy::Preset) continue;
        if (SetConsoleVariable(settings_, variable->name, value).ok) {
            setBy_[variable->name] = SetBy::Preset;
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

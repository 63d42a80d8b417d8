// The plugin's text input on any bytes, read four ways: as the config ini, as the quality presets
// ini (then each preset applied), as console lines, and as a command line of -cvar overrides.
// Every refusal says why and changes nothing; whatever is accepted, every variable holds a value
// it accepts, and the value it prints sets it again.
#include <hbao_plugin/ConfigFile.h>
#include <hbao_plugin/ConsoleCommands.h>
#include <hbao_plugin/ConsoleRegistry.h>
#include <hbao_plugin/ConsoleVariables.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "FuzzCheck.h"

namespace {

using namespace hbao::plugin;

bool Accepts(const ConsoleVariable& v, double value) {
    switch (v.type) {
        case ValueType::Bool:
            return value == 0.0 || value == 1.0;
        case ValueType::Choice:
            for (const Choice& c : v.choices)
                if (c.value == value) return true;
            return false;
        case ValueType::Int:
        case ValueType::Float:
            break;
    }
    if (!std::isfinite(value) || value > v.maximum) return false;
    if (v.type == ValueType::Int && value != std::floor(value)) return false;
    return v.minimumExclusive ? value > v.minimum : value >= v.minimum;
}

void CheckSettings(const ConsoleRegistry& registry, const char* after) {
    const ViewSettings settings = registry.Snapshot();
    for (const ConsoleVariable& v : ConsoleVariables()) {
        const double value = v.get(settings);
        FUZZ_CHECK(Accepts(v, value), "after %s, %s holds %.17g, outside %s", after, v.name, value,
                   AcceptedValues(v).c_str());
        // What the console prints for a value reads back as that value.
        const std::string text = FormatValue(v, settings);
        ViewSettings again = settings;
        const SetResult r = SetConsoleVariable(again, v.name, text);
        FUZZ_CHECK(r.ok && v.get(again) == value, "after %s, %s = %.17g prints '%s', which %s",
                   after, v.name, value, text.c_str(),
                   r.ok ? "sets another value" : r.message.c_str());
        FUZZ_CHECK(!registry.Describe(v.name).empty(), "%s: no description", v.name);
    }
}

bool SameSettings(const ViewSettings& a, const ViewSettings& b) {
    for (const ConsoleVariable& v : ConsoleVariables()) {
        const double x = v.get(a), y = v.get(b);
        if (!(x == y || (std::isnan(x) && std::isnan(y)))) return false;
    }
    return true;
}

void CheckReport(const LoadReport& report, const std::string& name) {
    FUZZ_CHECK(report.opened, "%s: text always opens", name.c_str());
    for (const std::string& problem : report.problems) {
        FUZZ_CHECK(problem.rfind(name + ":", 0) == 0, "%s: a problem without its line: '%s'",
                   name.c_str(), problem.c_str());
    }
}

// A command the registry refuses leaves it as it was.
void Execute(ConsoleRegistry& registry, std::string_view line, SetBy source) {
    const ViewSettings before = registry.Snapshot();
    const uint64_t generation = registry.Generation();
    const CommandResult r = ExecuteCommand(registry, line, source);
    if (!r.ok) {
        FUZZ_CHECK(!r.output.empty(), "'%.*s' refused without a reason",
                   static_cast<int>(line.size()), line.data());
        FUZZ_CHECK(registry.Generation() == generation && SameSettings(before, registry.Snapshot()),
                   "'%.*s' was refused (%s) but changed the settings",
                   static_cast<int>(line.size()), line.data(), r.output.c_str());
    }
}

std::vector<std::string> Lines(std::string_view text) {
    std::vector<std::string> lines;
    while (!text.empty()) {
        const size_t end = text.find('\n');
        lines.emplace_back(text.substr(0, end));
        if (end == std::string_view::npos) break;
        text.remove_prefix(end + 1);
    }
    return lines;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    // The first byte picks the source the lines are set by, so that priorities are exercised.
    const auto source = static_cast<SetBy>(size > 0 ? data[0] % 5 : 0);

    {
        ConsoleRegistry registry;
        const LoadReport report =
            LoadConfigText(registry, text, "fuzz.ini", "SystemSettings", source);
        CheckReport(report, "fuzz.ini");
        CheckSettings(registry, "the config ini");
    }
    {
        ConsoleRegistry registry;
        const LoadReport report = LoadQualityPresetsText(registry, text, "presets.ini");
        CheckReport(report, "presets.ini");
        for (const std::string& preset : registry.PresetNames()) {
            Execute(registry, "r.HBAO.Quality " + preset, source);
            CheckSettings(registry, "a preset");
        }
    }
    const std::vector<std::string> lines = Lines(text);
    {
        ConsoleRegistry registry;
        for (const std::string& line : lines)
            Execute(registry, line, source);
        CheckSettings(registry, "console lines");
    }
    {
        ConsoleRegistry registry;
        std::vector<const char*> argv = {"engine"};
        for (const std::string& line : lines)
            argv.push_back(line.c_str());
        const std::vector<CommandResult> results =
            ApplyCommandLine(registry, static_cast<int>(argv.size()), argv.data());
        for (const CommandResult& r : results)
            FUZZ_CHECK(r.ok || !r.output.empty(),
                       "a command-line override refused without a reason");
        CheckSettings(registry, "the command line");
    }
    return 0;
}

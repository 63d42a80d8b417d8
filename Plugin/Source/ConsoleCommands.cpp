#include <hbao_plugin/ConsoleCommands.h>

#include <algorithm>
#include <cctype>

namespace hbao::plugin {
namespace {

std::string_view Trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())))
        s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
        s.remove_suffix(1);
    return s;
}

struct Command {
    std::string_view name, argument;
};

// "name value", "name=value", "name = value", "name", "name ?".
Command Split(std::string_view line) {
    const size_t split = line.find_first_of(" \t=");
    const std::string_view name = Trim(line.substr(0, split));
    std::string_view argument =
        split == std::string_view::npos ? std::string_view{} : Trim(line.substr(split));
    if (!argument.empty() && argument.front() == '=') argument = Trim(argument.substr(1));
    return {name, argument};
}

bool IsVariable(std::string_view name) {
    return FindConsoleVariable(name) != nullptr || EqualsIgnoringCase(name, "r.HBAO.Quality");
}

}  // namespace

CommandResult ExecuteCommand(ConsoleRegistry& registry, std::string_view line, SetBy source) {
    line = Trim(line);
    if (line.empty() || line.front() == ';' || line.front() == '#') return {};
    const auto [name, argument] = Split(line);

    if (EqualsIgnoringCase(name, "r.HBAO.List")) {
        std::string all;
        for (const std::string& d : registry.DescribeAll())
            all += d + "\n";
        return {true, all};
    }
    if (EqualsIgnoringCase(name, "r.HBAO.Reset")) {
        registry.ResetToDefaults();
        return {true, "every r.HBAO variable is back at its default"};
    }
    const bool quality = EqualsIgnoringCase(name, "r.HBAO.Quality");
    const ConsoleVariable* variable = FindConsoleVariable(name);
    if (variable == nullptr && !quality) {
        return {false, "unknown command or console variable '" + std::string(name) +
                           "' (r.HBAO.List lists them)"};
    }
    if (argument.empty()) return {true, registry.Describe(name)};
    if (argument == "?") {
        if (quality) return {true, registry.Describe(name)};
        return {true, std::string(variable->name) + ": " + variable->help + " Accepts " +
                          AcceptedValues(*variable) + "."};
    }
    const SetResult r = registry.Set(name, argument, source);
    return {r.ok, r.ok ? registry.Describe(name) : r.message};
}

std::vector<CommandResult> ApplyCommandLine(ConsoleRegistry& registry, int argc,
                                            const char* const* argv) {
    std::vector<CommandResult> results;
    for (int i = 1; i < argc; ++i) {
        std::string_view arg = argv[i];
        std::string_view command;
        if (arg == "-cvar" || arg == "--cvar") {
            if (i + 1 >= argc) {
                results.push_back({false, std::string(arg) + " needs NAME=VALUE after it"});
                break;
            }
            command = argv[++i];
        } else if (arg.rfind("-cvar=", 0) == 0 || arg.rfind("--cvar=", 0) == 0) {
            command = arg.substr(arg.find('=') + 1);
        } else {
            continue;  // the engine's own argument
        }
        // An override sets: a variable with no value (`-cvar r.HBAO.Radius=`) is refused as the
        // same empty value in an ini file is, instead of printing the value to no one.
        const Command split = Split(Trim(command));
        if (split.argument.empty() && IsVariable(split.name)) {
            const SetResult r = registry.Set(split.name, split.argument, SetBy::CommandLine);
            results.push_back({r.ok, "-cvar " + std::string(command) + ": " +
                                         (r.ok ? registry.Describe(split.name) : r.message)});
            continue;
        }
        results.push_back(ExecuteCommand(registry, command, SetBy::CommandLine));
    }
    for (const std::string& m : registry.SettleCombinations())
        results.push_back({false, "-cvar: " + m});
    return results;
}

}  // namespace hbao::plugin

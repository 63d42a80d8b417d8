#include <hbao_plugin/ConfigFile.h>

#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string_view>

#include "RegularFile.h"

namespace hbao::plugin {
namespace {

constexpr std::string_view kPrefix = "r.HBAO.";

std::string_view Trim(std::string_view s) {
    const size_t first = s.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos) return {};
    return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

bool StartsWithIgnoringCase(std::string_view text, std::string_view prefix) {
    return text.size() >= prefix.size() &&
           EqualsIgnoringCase(text.substr(0, prefix.size()), prefix);
}

// One `name = value` line, with the section it is in and where it is.
struct Entry {
    std::string_view section, name, value;
    std::string where;  // "FILE:LINE"
};

using EntryHandler = std::function<void(const Entry&)>;
// One source of ini lines (a file or text): reports what keeps it from being read, and returns
// false where nothing could be.
using IniReader = std::function<bool(std::vector<std::string>*, const EntryHandler&)>;

// Reads the lines whole, of any length, and hands each entry to `onEntry`. The syntax is the
// usual ini one: `[section]`, `name = value` (or `name: value`), comment lines starting with ';'
// or '#', and a ';' after a space ending a value. A leading UTF-8 byte-order mark, as editors on
// Windows write, is skipped. Every malformed line is reported with its line and skipped, so that
// one typo does not hide the lines after it.
void ParseIni(std::istream& in, const std::string& sourceName, std::vector<std::string>* problems,
              const EntryHandler& onEntry) {
    std::string section;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        const std::string where = sourceName + ":" + std::to_string(number);
        const auto report = [&](const std::string& why) {
            problems->push_back(where + ": " + why);
        };
        std::string_view text(line);
        if (number == 1 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
        bool binary = false;
        for (char c : text) {
            const auto u = static_cast<unsigned char>(c);
            binary |= u < 0x20 && c != '\t' && c != '\r';
        }
        if (binary) {
            report("binary data");
            continue;
        }
        text = Trim(text);
        if (text.empty() || text.front() == ';' || text.front() == '#') continue;
        if (text.front() == '[') {
            const size_t close = text.find(']');
            if (close == std::string_view::npos) {
                report("unterminated section");
            } else {
                section = std::string(Trim(text.substr(1, close - 1)));
            }
            continue;
        }
        const size_t split = text.find_first_of("=:");
        if (split == std::string_view::npos) {
            report("missing '='");
            continue;
        }
        const std::string_view name = Trim(text.substr(0, split));
        std::string_view value = text.substr(split + 1);
        for (size_t i = 1; i < value.size(); ++i) {
            if (value[i] == ';' && (value[i - 1] == ' ' || value[i - 1] == '\t')) {
                value = value.substr(0, i);
                break;
            }
        }
        value = Trim(value);
        if (name.empty()) {
            report("no name before '" + std::string(1, text[split]) + "'");
            continue;
        }
        onEntry({section, name, value, where});
    }
}

IniReader FileReader(const std::string& path) {
    return [&path](std::vector<std::string>* problems, const EntryHandler& onEntry) {
        const std::string notRegular = WhyNotARegularFile(path);
        if (!notRegular.empty()) {
            problems->push_back(notRegular);
            return false;
        }
        std::ifstream in(path, std::ios::binary);
        if (!in) {
            problems->push_back(path + ": cannot be opened");
            return false;
        }
        ParseIni(in, path, problems, onEntry);
        return true;
    };
}

IniReader TextReader(std::string_view text, const std::string& sourceName) {
    return [text, &sourceName](std::vector<std::string>* problems, const EntryHandler& onEntry) {
        std::istringstream in{std::string(text)};
        ParseIni(in, sourceName, problems, onEntry);
        return true;
    };
}

// `sourceName` (the file's path, or the text's name) heads what the end of the file settles.
LoadReport ApplyConfig(ConsoleRegistry& registry, const IniReader& read, const std::string& section,
                       SetBy source, const std::string& sourceName) {
    LoadReport report;
    report.opened = read(&report.problems, [&](const Entry& e) {
        // Console names are case-insensitive, in a file as at the console: r.hbao.radius is
        // r.HBAO.Radius. Other prefixes belong to other systems.
        if (!StartsWithIgnoringCase(e.name, kPrefix)) return;
        if (!EqualsIgnoringCase(e.section, section)) {
            std::string where = "no section";
            if (!e.section.empty()) where.assign("[").append(e.section).append("]");
            report.problems.push_back(e.where + ": " + std::string(e.name) + " is in " + where +
                                      ", not in [" + section + "]; ignored");
            return;
        }
        const SetResult r = registry.Set(e.name, e.value, source);
        if (r.ok) {
            ++report.applied;
        } else {
            report.problems.push_back(e.where + ": " + r.message);
        }
    });
    for (const std::string& m : registry.SettleCombinations())
        report.problems.push_back(sourceName + ": " + m);
    return report;
}

LoadReport ApplyPresets(ConsoleRegistry& registry, const IniReader& read) {
    LoadReport report;
    std::map<std::string, QualityPreset> presets;
    report.opened = read(&report.problems, [&](const Entry& e) {
        if (e.section.empty()) {
            report.problems.push_back(e.where + ": " + std::string(e.name) +
                                      " is before any [preset] section; ignored");
            return;
        }
        if (FindConsoleVariable(e.name) == nullptr) {
            report.problems.push_back(e.where + ": preset " + std::string(e.section) +
                                      ": unknown console variable '" + std::string(e.name) + "'");
        }
        presets[std::string(e.section)].emplace_back(e.name, e.value);
    });
    if (!report.opened) return report;
    for (auto& [name, preset] : presets) {
        report.applied += static_cast<int>(preset.size());
        registry.DefinePreset(name, std::move(preset));
    }
    return report;
}

}  // namespace

LoadReport LoadConfigFile(ConsoleRegistry& registry, const std::string& path,
                          const std::string& section, SetBy source) {
    return ApplyConfig(registry, FileReader(path), section, source, path);
}

LoadReport LoadQualityPresets(ConsoleRegistry& registry, const std::string& path) {
    return ApplyPresets(registry, FileReader(path));
}

LoadReport LoadConfigText(ConsoleRegistry& registry, std::string_view text,
                          const std::string& sourceName, const std::string& section, SetBy source) {
    return ApplyConfig(registry, TextReader(text, sourceName), section, source, sourceName);
}

LoadReport LoadQualityPresetsText(ConsoleRegistry& registry, std::string_view text,
                                  const std::string& sourceName) {
    return ApplyPresets(registry, TextReader(text, sourceName));
}

}  // namespace hbao::plugin

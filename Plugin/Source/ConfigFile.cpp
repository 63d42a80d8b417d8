#include <hbao_plugin/ConfigFile.h>
#include <ini.h>

#include <cctype>
#include <cstdio>
#include <cstring>
#include <map>
#include <string_view>

namespace hbao::plugin {
namespace {

// inih parses; this reader hands it the file line by line, counts lines (so the handler knows
// where it is) and takes out the lines inih would reject, reporting each one: inih itself only
// reports the first bad line of a file.
struct Reader {
    FILE* file;
    const std::string* path;
    int line = 0;
    std::vector<std::string>* problems;
};

char* ReadLine(char* buffer, int size, void* stream) {
    auto* r = static_cast<Reader*>(stream);
    if (std::fgets(buffer, size, r->file) == nullptr) return nullptr;
    ++r->line;
    std::string_view text(buffer);
    const auto report = [&](const char* why) {
        r->problems->push_back(*r->path + ":" + std::to_string(r->line) + ": " + why);
        buffer[0] = '\0';  // inih sees a blank line
    };
    for (char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x20 && c != '\t' && c != '\n' && c != '\r') {
            report("binary data");
            return buffer;
        }
    }
    size_t first = text.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos || text[first] == ';' || text[first] == '#') return buffer;
    if (text[first] == '[') {
        if (text.find(']', first) == std::string_view::npos) report("unterminated section");
    } else if (text.find('=') == std::string_view::npos &&
               text.find(':') == std::string_view::npos) {
        report("missing '='");
    }
    return buffer;
}

struct Apply {
    ConsoleRegistry* registry;
    const std::string* section;
    SetBy source;
    Reader* reader;
    LoadReport* report;
};

int OnEntry(void* user, const char* section, const char* name, const char* value) {
    auto* a = static_cast<Apply*>(user);
    if (*a->section != section) return 1;
    if (std::string_view(name).substr(0, 7) != "r.HBAO.") return 1;  // another system's
    const SetResult r = a->registry->Set(name, value, a->source);
    if (r.ok) {
        ++a->report->applied;
    } else {
        a->report->problems.push_back(*a->reader->path + ":" + std::to_string(a->reader->line) +
                                      ": " + r.message);
    }
    return 1;  // keep going: one bad value does not stop the file
}

struct Collect {
    std::map<std::string, QualityPreset>* presets;
};

int OnPresetEntry(void* user, const char* section, const char* name, const char* value) {
    (*static_cast<Collect*>(user)->presets)[section].emplace_back(name, value);
    return 1;
}

template <typename Handler, typename State>
bool Parse(const std::string& path, Handler handler, State* state, Reader* reader) {
    reader->file = std::fopen(path.c_str(), "rb");
    if (reader->file == nullptr) return false;
    ini_parse_stream(ReadLine, reader, handler, state);
    std::fclose(reader->file);
    return true;
}

}  // namespace

LoadReport LoadConfigFile(ConsoleRegistry& registry, const std::string& path,
                          const std::string& section, SetBy source) {
    LoadReport report;
    Reader reader{nullptr, &path, 0, &report.problems};
    Apply apply{&registry, &section, source, &reader, &report};
    report.opened = Parse(path, OnEntry, &apply, &reader);
    if (!report.opened) report.problems.push_back(path + ": cannot be opened");
    return report;
}

LoadReport LoadQualityPresets(ConsoleRegistry& registry, const std::string& path) {
    LoadReport report;
    std::map<std::string, QualityPreset> presets;
    Collect collect{&presets};
    Reader reader{nullptr, &path, 0, &report.problems};
    report.opened = Parse(path, OnPresetEntry, &collect, &reader);
    if (!report.opened) {
        report.problems.push_back(path + ": cannot be opened");
        return report;
    }
    for (auto& [name, preset] : presets) {
        for (const auto& [variable, value] : preset) {
            if (FindConsoleVariable(variable) == nullptr) {
                report.problems.push_back(path + ": preset " + name +
                                          ": unknown console variable '" + variable + "'");
            }
        }
        report.applied += static_cast<int>(preset.size());
        registry.DefinePreset(name, std::move(preset));
    }
    return report;
}

}  // namespace hbao::plugin

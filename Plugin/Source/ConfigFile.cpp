#include <hbao_plugin/ConfigFile.h>
#include <hbao_plugin/ConsoleVariables.h>
#include <ini.h>

#include <cstdio>
#include <string_view>

namespace hbao::plugin {
namespace {

struct ParseState {
    const std::string* section;
    ViewSettings* settings;
    std::string firstError;
};

int OnEntry(void* user, const char* section, const char* name, const char* value) {
    auto* state = static_cast<ParseState*>(user);
    if (*state->section != section) return 1;
    const std::string_view key(name);
    if (key.substr(0, 7) != "r.HBAO.") return 1;  // another system's variable
    const SetResult result = SetConsoleVariable(*state->settings, key, value);
    if (!result.ok && state->firstError.empty()) state->firstError = result.message;
    return result.ok ? 1 : 0;
}

}  // namespace

LoadResult LoadConfigFile(const std::string& path, const std::string& section,
                          ViewSettings& settings) {
    ParseState state{&section, &settings, {}};
    const int line = ini_parse(path.c_str(), OnEntry, &state);
    if (line == 0) return {};
    if (line < 0) return {false, path + ": cannot be opened"};
    const std::string why = state.firstError.empty() ? "syntax error" : state.firstError;
    return {false, path + ":" + std::to_string(line) + ": " + why};
}

}  // namespace hbao::plugin

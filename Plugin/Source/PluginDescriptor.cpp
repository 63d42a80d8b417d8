#include <hbao/Version.h>
#include <hbao_plugin/PluginDescriptor.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "RegularFile.h"

namespace hbao::plugin {
namespace {

using nlohmann::json;

// Thrown by the checks below and turned into the refusal message; never escapes this file.
struct Invalid {
    std::string field, why;
};

const json& Field(const json& object, const char* key, const std::string& path) {
    const auto it = object.find(key);
    if (it == object.end()) throw Invalid{path + key, "is missing"};
    return *it;
}

std::string String(const json& object, const char* key, const std::string& path,
                   bool allowEmpty = false) {
    const json& v = Field(object, key, path);
    if (!v.is_string()) throw Invalid{path + key, "must be a string"};
    std::string s = v.get<std::string>();
    if (!allowEmpty && s.empty()) throw Invalid{path + key, "must not be empty"};
    return s;
}

void Identifier(const std::string& s, const std::string& field) {
    const bool ok = !s.empty() && std::isalpha(static_cast<unsigned char>(s[0])) &&
                    std::all_of(s.begin(), s.end(), [](char c) {
                        return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
                    });
    if (!ok)
        throw Invalid{field, "'" + s + "' must be letters, digits and _, starting with a letter"};
}

void OneOf(const std::string& s, std::initializer_list<const char*> choices,
           const std::string& field) {
    std::string list;
    for (const char* c : choices) {
        if (s == c) return;
        list += (list.empty() ? "" : ", ") + std::string(c);
    }
    throw Invalid{field, "'" + s + "' is not one of " + list};
}

std::vector<std::string> Strings(const json& object, const char* key, const std::string& path,
                                 std::initializer_list<const char*> choices, bool nonEmpty) {
    const json& v = Field(object, key, path);
    if (!v.is_array()) throw Invalid{path + key, "must be an array"};
    if (nonEmpty && v.empty()) throw Invalid{path + key, "must not be empty"};
    std::vector<std::string> out;
    std::set<std::string> seen;
    for (size_t i = 0; i < v.size(); ++i) {
        const std::string field = path + key + "[" + std::to_string(i) + "]";
        if (!v[i].is_string()) throw Invalid{field, "must be a string"};
        std::string s = v[i].get<std::string>();
        if (s.empty()) throw Invalid{field, "must not be empty"};
        if (choices.size() > 0) OneOf(s, choices, field);
        if (!seen.insert(s).second) throw Invalid{field, "'" + s + "' is listed twice"};
        out.push_back(s);
    }
    return out;
}

void NoOtherKeys(const json& object, std::initializer_list<const char*> keys,
                 const std::string& path) {
    for (const auto& item : object.items()) {
        const std::string& key = item.key();
        if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; })) {
            throw Invalid{path + key, "is not a descriptor field"};
        }
    }
}

void Check(const json& root, PluginDescriptor* d) {
    if (!root.is_object()) throw Invalid{"(root)", "must be an object"};
    NoOtherKeys(
        root,
        {"schemaVersion", "name", "displayName", "version", "versionCode", "description",
         "category", "license", "modules", "configFiles", "consoleVariablePrefix", "thirdParty"},
        "");
    const json& schema = Field(root, "schemaVersion", "");
    if (!schema.is_number_integer() || schema.get<int>() != 1) {
        throw Invalid{"schemaVersion", "must be 1 (this plugin reads schema version 1)"};
    }
    d->schemaVersion = 1;
    d->name = String(root, "name", "");
    Identifier(d->name, "name");
    d->displayName = String(root, "displayName", "");
    d->description = String(root, "description", "");
    d->category = String(root, "category", "");
    d->license = String(root, "license", "");

    const std::string version = String(root, "version", "");
    unsigned major = 0, minor = 0, patch = 0;
    char extra = 0;
    const bool digitsOnly = std::all_of(version.begin(), version.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c)) || c == '.';
    });
    // Written back, the numbers must give the same text: no leading zero (the schema's pattern
    // refuses "00.1.0") and none past what an unsigned holds.
    if (!digitsOnly ||
        std::sscanf(version.c_str(), "%u.%u.%u%c", &major, &minor, &patch, &extra) != 3 ||
        version !=
            std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch)) {
        throw Invalid{"version", "'" + version +
                                     "' is not MAJOR.MINOR.PATCH (decimal numbers without "
                                     "leading zeros)"};
    }
    const Version library = GetLibraryVersion();
    if (major != library.major || minor != library.minor) {
        throw Invalid{"version",
                      version + " is not served by library " + std::to_string(library.major) + "." +
                          std::to_string(library.minor) + "." + std::to_string(library.patch) +
                          " (major and minor must match)"};
    }
    d->versionMajor = major;
    d->versionMinor = minor;
    d->versionPatch = patch;
    const json& code = Field(root, "versionCode", "");
    if (!code.is_number_integer() || code.get<int64_t>() < 1) {
        throw Invalid{"versionCode", "must be an integer >= 1"};
    }
    d->versionCode = code.get<int64_t>();

    const json& modules = Field(root, "modules", "");
    if (!modules.is_array() || modules.empty())
        throw Invalid{"modules", "must be a non-empty array"};
    for (size_t i = 0; i < modules.size(); ++i) {
        const std::string path = "modules[" + std::to_string(i) + "].";
        const json& m = modules[i];
        if (!m.is_object()) throw Invalid{path.substr(0, path.size() - 1), "must be an object"};
        NoOtherKeys(m, {"name", "type", "loadingPhase", "platforms", "rhis"}, path);
        PluginModule module;
        module.name = String(m, "name", path);
        Identifier(module.name, path + "name");
        module.type = String(m, "type", path);
        OneOf(module.type, {"Runtime", "Editor"}, path + "type");
        module.loadingPhase = String(m, "loadingPhase", path);
        OneOf(module.loadingPhase, {"PreDefault", "Default", "PostConfigInit", "PostEngineInit"},
              path + "loadingPhase");
        module.platforms = Strings(m, "platforms", path, {"Linux", "Windows"}, true);
        module.rhis = Strings(m, "rhis", path, {"D3D11", "D3D12", "OpenGL", "Vulkan"}, true);
        d->modules.push_back(std::move(module));
    }
    d->configFiles = Strings(root, "configFiles", "", {}, false);
    d->consoleVariablePrefix = String(root, "consoleVariablePrefix", "");
    if (d->consoleVariablePrefix != "r.HBAO.") {
        throw Invalid{"consoleVariablePrefix",
                      "'" + d->consoleVariablePrefix + "': the variables are named r.HBAO.*"};
    }
    const json& thirdParty = Field(root, "thirdParty", "");
    if (!thirdParty.is_array()) throw Invalid{"thirdParty", "must be an array"};
    for (size_t i = 0; i < thirdParty.size(); ++i) {
        const std::string path = "thirdParty[" + std::to_string(i) + "].";
        const json& t = thirdParty[i];
        if (!t.is_object()) throw Invalid{path.substr(0, path.size() - 1), "must be an object"};
        NoOtherKeys(t, {"name", "debianPackage", "version", "license"}, path);
        d->thirdParty.push_back({String(t, "name", path), String(t, "debianPackage", path),
                                 String(t, "version", path), String(t, "license", path)});
    }
}

// "NAME:LINE:COLUMN: not valid JSON: why", LINE and COLUMN (1-based, the column in bytes) of the
// character the parser stopped at.
std::string JsonErrorMessage(const std::string& text, const std::string& sourceName,
                             const json::parse_error& error) {
    // error.byte counts the characters read, the offending one included (one past the end at an
    // unexpected end of input).
    const size_t at = std::min<size_t>(error.byte == 0 ? 0 : error.byte - 1, text.size());
    size_t line = 1, lineStart = 0;
    for (size_t i = 0; i < at; ++i) {
        if (text[i] == '\n') {
            ++line;
            lineStart = i + 1;
        }
    }
    // what() is "[json.exception.parse_error.N] parse error at line L, column C: why".
    std::string why = error.what();
    const size_t parseError = why.find("parse error");
    const size_t colon = parseError == std::string::npos ? parseError : why.find(": ", parseError);
    if (colon != std::string::npos) why = why.substr(colon + 2);
    return sourceName + ":" + std::to_string(line) + ":" + std::to_string(at - lineStart + 1) +
           ": not valid JSON: " + why;
}

}  // namespace

DescriptorResult ParsePluginDescriptor(const std::string& text, const std::string& sourceName,
                                       PluginDescriptor* descriptor) {
    json root;
    try {
        root = json::parse(text);
    } catch (const json::parse_error& error) {
        return {false, JsonErrorMessage(text, sourceName, error)};
    } catch (const json::out_of_range& error) {
        // A number past the range of a double ("1e400"): nlohmann/json reports it as out of
        // range, without the position a parse error has.
        std::string why = error.what();
        const size_t tag = why.find("] ");
        if (tag != std::string::npos) why = why.substr(tag + 2);
        return {false, sourceName + ": not valid JSON: " + why};
    }
    PluginDescriptor d;
    try {
        Check(root, &d);
    } catch (const Invalid& invalid) {
        return {false, sourceName + ": " + invalid.field + ": " + invalid.why};
    }
    *descriptor = std::move(d);
    return {};
}

DescriptorResult LoadPluginDescriptor(const std::string& path, PluginDescriptor* descriptor) {
    const std::string notRegular = WhyNotARegularFile(path);
    if (!notRegular.empty()) return {false, notRegular};
    std::ifstream in(path, std::ios::binary);
    if (!in) return {false, path + ": cannot be opened"};
    std::stringstream text;
    text << in.rdbuf();
    return ParsePluginDescriptor(text.str(), path, descriptor);
}

}  // namespace hbao::plugin

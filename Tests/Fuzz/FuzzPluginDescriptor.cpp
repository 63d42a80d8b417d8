// plugin.json on any bytes: refused with a message that starts with the file's name, or accepted
// only where Plugin/plugin.schema.json accepts it too (the rules the parser says it applies).
#include <hbao/Version.h>
#include <hbao_plugin/PluginDescriptor.h>

#include <algorithm>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "FuzzCheck.h"

namespace {

using hbao::plugin::PluginDescriptor;

// The schema's patterns, by hand (std::regex recurses once per character).
bool IsDigit(char c) {
    return c >= '0' && c <= '9';
}
bool IsLetter(char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
}

// ^(0|[1-9][0-9]*)\.(0|[1-9][0-9]*)\.(0|[1-9][0-9]*)$
bool IsSchemaVersion(const std::string& s) {
    size_t i = 0;
    for (int part = 0; part < 3; ++part) {
        if (part > 0 && (i >= s.size() || s[i++] != '.')) return false;
        const size_t start = i;
        while (i < s.size() && IsDigit(s[i]))
            ++i;
        if (i == start || (s[start] == '0' && i - start > 1)) return false;
    }
    return i == s.size();
}

// ^[A-Za-z][A-Za-z0-9_]*$
bool IsIdentifier(const std::string& s) {
    return !s.empty() && IsLetter(s[0]) && std::all_of(s.begin(), s.end(), [](char c) {
        return IsLetter(c) || IsDigit(c) || c == '_';
    });
}

bool AllOf(const std::vector<std::string>& values, std::initializer_list<const char*> choices) {
    std::set<std::string> seen;
    for (const std::string& v : values) {
        if (std::none_of(choices.begin(), choices.end(), [&](const char* c) { return v == c; }))
            return false;
        if (!seen.insert(v).second) return false;
    }
    return !values.empty();
}

// What the schema asks of an accepted descriptor, checked on the JSON where the parsed struct
// cannot tell (a version string, an integer the struct holds narrower).
void CheckAccepted(const std::string& text, const PluginDescriptor& d) {
    const nlohmann::json root = nlohmann::json::parse(text);
    FUZZ_CHECK(root.at("schemaVersion") == 1, "schemaVersion %s accepted",
               root.at("schemaVersion").dump().c_str());
    const std::string version = root.at("version").get<std::string>();
    FUZZ_CHECK(IsSchemaVersion(version), "version '%s' accepted; the schema's pattern refuses it",
               version.c_str());
    FUZZ_CHECK(version == std::to_string(d.versionMajor) + "." + std::to_string(d.versionMinor) +
                              "." + std::to_string(d.versionPatch),
               "version '%s' read as %u.%u.%u", version.c_str(), d.versionMajor, d.versionMinor,
               d.versionPatch);
    const hbao::Version library = hbao::GetLibraryVersion();
    FUZZ_CHECK(d.versionMajor == library.major && d.versionMinor == library.minor,
               "version %s accepted by library %u.%u", version.c_str(), library.major,
               library.minor);
    FUZZ_CHECK(root.at("versionCode") == d.versionCode && d.versionCode >= 1,
               "versionCode %s read as %lld", root.at("versionCode").dump().c_str(),
               static_cast<long long>(d.versionCode));
    FUZZ_CHECK(IsIdentifier(d.name), "name '%s'", d.name.c_str());
    FUZZ_CHECK(!d.displayName.empty() && !d.description.empty() && !d.category.empty() &&
                   !d.license.empty(),
               "an empty string accepted");
    FUZZ_CHECK(!d.modules.empty(), "no module");
    for (const hbao::plugin::PluginModule& m : d.modules) {
        FUZZ_CHECK(IsIdentifier(m.name), "module name '%s'", m.name.c_str());
        FUZZ_CHECK(m.type == "Runtime" || m.type == "Editor", "module type '%s'", m.type.c_str());
        FUZZ_CHECK(AllOf(m.platforms, {"Linux", "Windows"}), "module %s's platforms",
                   m.name.c_str());
        FUZZ_CHECK(AllOf(m.rhis, {"D3D11", "D3D12", "OpenGL", "Vulkan"}), "module %s's rhis",
                   m.name.c_str());
    }
    for (const std::string& file : d.configFiles)
        FUZZ_CHECK(!file.empty(), "an empty config file name");
    FUZZ_CHECK(d.consoleVariablePrefix == "r.HBAO.", "prefix '%s'",
               d.consoleVariablePrefix.c_str());
    for (const hbao::plugin::ThirdPartyEntry& t : d.thirdParty) {
        FUZZ_CHECK(
            !t.name.empty() && !t.debianPackage.empty() && !t.version.empty() && !t.license.empty(),
            "an empty thirdParty string");
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    PluginDescriptor descriptor;
    descriptor.name = "untouched";
    const hbao::plugin::DescriptorResult r =
        hbao::plugin::ParsePluginDescriptor(text, "plugin.json", &descriptor);
    if (!r.ok) {
        FUZZ_CHECK(r.message.rfind("plugin.json:", 0) == 0 && r.message.size() > 13,
                   "refused with '%s'", r.message.c_str());
        FUZZ_CHECK(descriptor.name == "untouched" && descriptor.modules.empty(),
                   "a refused descriptor was written");
        return 0;
    }
    FUZZ_CHECK(r.message.empty(), "accepted with '%s'", r.message.c_str());
    CheckAccepted(text, descriptor);
    return 0;
}

// plugin.json: reading and checking the descriptor at start-up. The rules are those of
// Plugin/plugin.schema.json (which CI also checks the file against with a standard validator);
// a descriptor that breaks one, or whose version the library cannot serve, is refused with a
// message naming the field.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hbao::plugin {

struct PluginModule {
    std::string name, type, loadingPhase;
    std::vector<std::string> platforms, rhis;
};

struct ThirdPartyEntry {
    std::string name, debianPackage, version, license;
};

struct PluginDescriptor {
    int schemaVersion = 0;
    std::string name, displayName, description, category, license;
    uint32_t versionMajor = 0, versionMinor = 0, versionPatch = 0;
    int64_t versionCode = 0;
    std::vector<PluginModule> modules;
    std::vector<std::string> configFiles;
    std::string consoleVariablePrefix;
    std::vector<ThirdPartyEntry> thirdParty;
};

struct DescriptorResult {
    bool ok = true;
    std::string message;  // "plugin.json: modules[0].rhis[1]: 'Metal' is not one of ..."
};

DescriptorResult LoadPluginDescriptor(const std::string& path, PluginDescriptor* descriptor);
// The same checks on text already read (the engine may keep the file elsewhere).
DescriptorResult ParsePluginDescriptor(const std::string& text, const std::string& sourceName,
                                       PluginDescriptor* descriptor);

}  // namespace hbao::plugin

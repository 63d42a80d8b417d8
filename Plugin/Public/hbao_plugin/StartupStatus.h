// Why the plugin refuses to start. These are the plugin's own refusals (its descriptor, the
// engine's RHI and device); the library's Status stays for what a context reports, so the
// library knows nothing of plugins.
#pragma once

#include <cstdint>
#include <string>

namespace hbao::plugin {

enum class StartupStatus : int32_t {
    Ok = 0,
    AlreadyStarted,
    InvalidPluginDescriptor,  // plugin.json is malformed or its version is not served
    RhiNotListed,             // the engine's RHI is not among the descriptor's modules' RHIs
    BackendNotBuilt,          // the engine's RHI has no backend in this build
    MissingEngineDevice,      // the adapter gave no device for its RHI
    Count                     // not a status: the number of codes
};

// A short stable name ("InvalidPluginDescriptor") and a human-readable sentence for each code.
const char* StartupStatusName(StartupStatus status);
const char* StartupStatusMessage(StartupStatus status);

// What StartUp returns: the code and a detail naming what was wrong (the same line the adapter's
// log receives). Start-up runs once, so the detail may allocate.
struct StartupResult {
    StartupStatus status = StartupStatus::Ok;
    std::string detail;

    bool Ok() const { return status == StartupStatus::Ok; }
    explicit operator bool() const { return Ok(); }
};

}  // namespace hbao::plugin

#include <hbao_plugin/StartupStatus.h>

#include <cstddef>

namespace hbao::plugin {
namespace {

struct StatusText {
    const char* name;
    const char* message;
};

// Indexed by StartupStatus; the static_assert below keeps it the same length as the enum.
constexpr StatusText kStatusTexts[] = {
    {"Ok", "Success."},
    {"AlreadyStarted", "The plugin is already started."},
    {"InvalidPluginDescriptor",
     "plugin.json is malformed or names a version the library does "
     "not serve."},
    {"RhiNotListed", "The engine renders with an RHI that plugin.json does not list."},
    {"BackendNotBuilt", "The engine's RHI has no backend in this build."},
    {"MissingEngineDevice", "The engine gave no device for the RHI it renders with."},
};
static_assert(sizeof(kStatusTexts) / sizeof(kStatusTexts[0]) ==
                  static_cast<size_t>(StartupStatus::Count),
              "every StartupStatus needs a name and a message");

const StatusText* Find(StartupStatus status) {
    const auto index = static_cast<int32_t>(status);
    if (index < 0 || index >= static_cast<int32_t>(StartupStatus::Count)) return nullptr;
    return &kStatusTexts[index];
}

}  // namespace

const char* StartupStatusName(StartupStatus status) {
    const StatusText* text = Find(status);
    return text ? text->name : "UnknownStartupStatus";
}

const char* StartupStatusMessage(StartupStatus status) {
    const StatusText* text = Find(status);
    return text ? text->message : "The status code names nothing.";
}

}  // namespace hbao::plugin

#include "FrameEngine.h"

#include <cstdio>
#include <stdexcept>

namespace hbao::mini {

void FrameEngine::StartPlugin(const PluginStartup& startup) {
    printInfo_ = startup.printInfo;
    arguments_ = startup.arguments;
    argv_.clear();
    argv_.push_back("hbao_mini_engine");
    for (const std::string& a : arguments_)
        argv_.push_back(a.c_str());
    plugin::StartupOptions options;
    options.descriptorPath = startup.descriptorPath;
    options.configDirectory = startup.configDirectory;
    options.userConfig = startup.userConfig;
    options.argc = static_cast<int>(argv_.size());
    options.argv = argv_.data();
    options.injectionPoint = plugin::InjectionPoint::BeforeTonemap;
    const plugin::StartupResult r = plugin_.StartUp(*this, options);
    if (!r) throw std::runtime_error(std::string("the HBAO+ plugin did not start: ") + r.detail);
}

Result FrameEngine::NothingToRender() {
    Result r;
    r.status = Status::NullArgument;
    std::snprintf(r.detail, sizeof(r.detail), "no scene loaded or no post-process pass");
    return r;
}

void FrameEngine::RegisterPostProcessPass(plugin::InjectionPoint, const char*) {
    // The mini-engine has one post-process slot: RenderFrame calls the plugin after the scene.
    passRegistered_ = true;
}

void FrameEngine::Log(plugin::LogLevel level, const char* message) {
    if (level == plugin::LogLevel::Info) {
        if (printInfo_) std::printf("  %s\n", message);
        return;
    }
    problems_.emplace_back(message);
    std::fprintf(stderr, "%s: %s\n", level == plugin::LogLevel::Error ? "error" : "warning",
                 message);
}

}  // namespace hbao::mini

#include "CommandLine.h"

#include <hbao_plugin/ConsoleCommands.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace hbao::mini {

SplitArguments SplitCvarArguments(int argc, char** argv) {
    SplitArguments out;
    for (int i = 0; i < argc; ++i) {
        if (i > 0 && std::strcmp(argv[i], "-cvar") == 0) {
            out.cvars.emplace_back(argv[i]);
            if (i + 1 < argc) out.cvars.emplace_back(argv[++i]);
        } else if (i > 0 && std::strncmp(argv[i], "-cvar=", 6) == 0) {
            out.cvars.emplace_back(argv[i]);
        } else {
            out.forCli.push_back(argv[i]);
        }
    }
    return out;
}

std::string BundledScenePath() {
    return HBAO_BUNDLED_SCENE;
}

bool LoadScene(const std::string& path, GltfScene* scene, std::string* error,
               const GltfLoadOptions& options) {
    const GltfLoadResult loaded = LoadGltfScene(path, scene, options);
    if (!loaded.ok) {
        *error = loaded.message;
        return false;
    }
    for (const std::string& w : loaded.warnings)
        std::fprintf(stderr, "warning: %s\n", w.c_str());
    return true;
}

GltfLoadOptions MakeLoadOptions(const MainOptions& o) {
    GltfLoadOptions options;
    options.allowFilesOutsideSceneFolder = o.allowFilesOutsideSceneFolder;
    return options;
}

void PrintCameras(const GltfScene& scene) {
    if (scene.cameras.empty()) std::printf("the scene has no cameras: --camera auto frames it\n");
    for (size_t i = 0; i < scene.cameras.size(); ++i) {
        const GltfCamera& c = scene.cameras[i];
        std::printf("%2zu  %-16s %s", i, c.name.c_str(),
                    c.orthographic ? "orthographic" : "perspective");
        if (c.orthographic)
            std::printf(" ymag %.3g, near %.3g, far %.3g\n", c.ymag, c.znear, c.zfar);
        else if (c.zfar > 0.0)
            std::printf(" yfov %.1f deg, near %.3g, far %.3g\n", c.yfov * 57.29578, c.znear,
                        c.zfar);
        else
            std::printf(" yfov %.1f deg, near %.3g, infinite far\n", c.yfov * 57.29578, c.znear);
    }
}

bool ChooseCamera(const GltfScene& scene, const std::string& choice, double aspect,
                  ViewCamera* camera, std::string* error) {
    if (choice == "auto" || (choice.empty() && scene.cameras.empty())) {
        *camera = AutoCamera(scene, aspect);
        camera->source =
            "the automatic camera" + std::string(choice.empty() ? "" : ", --camera auto");
        return true;
    }
    const std::string wanted = choice.empty() ? "0" : choice;
    for (size_t i = 0; i < scene.cameras.size(); ++i) {
        if (scene.cameras[i].name == wanted || std::to_string(i) == wanted) {
            *camera = FromGltf(scene.cameras[i], aspect);
            camera->source = "glTF camera " + std::to_string(scene.cameras[i].camera) +
                             " of node " + std::to_string(scene.cameras[i].node) +
                             (choice.empty() ? ", the first camera" : ", --camera " + choice);
            return true;
        }
    }
    std::string known = "auto";
    for (size_t i = 0; i < scene.cameras.size(); ++i)
        known += ", " + std::to_string(i) + " (" + scene.cameras[i].name + ")";
    *error = "--camera " + wanted + ": the scene has no such camera; it has " + known;
    return false;
}

EngineOptions MakeEngineOptions(const MainOptions& o, bool swapchain,
                                std::vector<const char*> instanceExtensions) {
    EngineOptions e;
    e.device.gpuName = o.gpu;
    e.device.validation = o.validation;
    e.device.gpuTimeoutSeconds = o.gpuTimeoutSeconds;
    e.device.swapchain = swapchain;
    e.device.instanceExtensions = std::move(instanceExtensions);
    e.descriptorPath = HBAO_PLUGIN_DESCRIPTOR;
    e.configDirectory = HBAO_CONFIG_DIR;
    e.userConfig = o.userConfig;
    e.arguments = o.cvarArguments;
    return e;
}

bool RunExecCommands(FrameEngine& engine, const std::vector<std::string>& commands) {
    // A refused -cvar override or config line has been logged by the plugin; an engine would go
    // on with the old value, the main job stops so that a typo does not pass unnoticed.
    if (!engine.Problems().empty()) {
        std::fprintf(stderr, "error: the plugin refused part of the configuration (above)\n");
        return false;
    }
    for (const std::string& command : commands) {
        const plugin::CommandResult r =
            plugin::ExecuteCommand(engine.Plugin().Console(), command, plugin::SetBy::Console);
        if (!r.ok) {
            std::fprintf(stderr, "error: --exec \"%s\": %s\n", command.c_str(), r.output.c_str());
            return false;
        }
        if (!r.output.empty()) std::printf("  %s\n", r.output.c_str());
    }
    return true;
}

bool ReportValidationMessages(const FrameEngine& engine) {
    const std::vector<std::string> messages = engine.DriverMessages();
    for (const std::string& m : messages)
        std::fprintf(stderr, "validation: %s\n", m.c_str());
    if (!messages.empty())
        std::fprintf(stderr, "error: %zu validation message(s)\n", messages.size());
    return !messages.empty();
}

std::unique_ptr<MiniEngine> StartEngineWithScene(const std::string& scenePath, GltfScene* scene,
                                                 bool validation) {
    MainOptions options;
    options.validation = validation;
    EngineOptions engineOptions = MakeEngineOptions(options, false, {});
    engineOptions.printInfo = false;
    auto engine = std::make_unique<MiniEngine>(engineOptions);
    std::string error;
    if (!LoadScene(scenePath, scene, &error)) throw std::runtime_error(error);
    engine->LoadScene(*scene);
    return engine;
}

}  // namespace hbao::mini

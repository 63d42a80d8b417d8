#include "CommandLine.h"

#include <hbao_plugin/ConsoleCommands.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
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

namespace {

std::string Vec3Text(const glm::dvec3& v) {
    char text[96];
    std::snprintf(text, sizeof(text), "%.4g,%.4g,%.4g", v.x, v.y, v.z);
    return text;
}

// "x,y,z": three finite numbers, or false naming the option.
bool ParseVec3(const std::string& text, const char* option, glm::dvec3* v, std::string* error) {
    double c[3];
    size_t at = 0;
    for (int i = 0; i < 3; ++i) {
        const size_t end = i < 2 ? text.find(',', at) : text.size();
        const std::string part = end == std::string::npos ? "" : text.substr(at, end - at);
        char* stop = nullptr;
        c[i] = part.empty() ? 0.0 : std::strtod(part.c_str(), &stop);
        if (part.empty() || *stop != '\0' || !std::isfinite(c[i])) {
            *error = std::string(option) + " " + text + ": expected three finite numbers, x,y,z";
            return false;
        }
        at = end + 1;
    }
    *v = glm::dvec3(c[0], c[1], c[2]);
    return true;
}

}  // namespace

void PrintCameras(const GltfScene& scene, const MainOptions& options, double aspect) {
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
    glm::dvec3 up(0.0, 1.0, 0.0);
    std::string ignored;
    if (!options.up.empty() && options.eye.empty() &&
        ParseVec3(options.up, "--up", &up, &ignored) && !(glm::length(up) > 0.0))
        up = glm::dvec3(0.0, 1.0, 0.0);
    const ViewCamera automatic = AutoCamera(scene, aspect, up);
    std::printf("auto  --camera auto: --eye %s --target %s --up %s --fovy 60%s\n",
                Vec3Text(automatic.eye).c_str(),
                Vec3Text((scene.boundsMin + scene.boundsMax) * 0.5).c_str(), Vec3Text(up).c_str(),
                scene.cameras.empty() ? " (the default: the file has no cameras)" : "");
    if (!options.eye.empty() || !options.target.empty()) {
        ViewCamera own;
        std::string error;
        if (ChooseCommandLineCamera(scene, options, aspect, &own, &error))
            std::printf("command line  %s\n", own.source.c_str());
        else
            std::printf("command line  not usable: %s\n", error.c_str());
    }
}

bool ChooseCommandLineCamera(const GltfScene& scene, const MainOptions& o, double aspect,
                             ViewCamera* camera, std::string* error) {
    const bool own = !o.eye.empty() || !o.target.empty();
    if (!own) {
        if (!o.fovy.empty()) {
            *error = "--fovy shapes the command line's camera: give --eye and --target too";
            return false;
        }
        if (!o.up.empty()) {
            const bool automatic =
                o.camera == "auto" || (o.camera.empty() && scene.cameras.empty());
            if (!automatic) {
                *error =
                    "--up turns the command line's camera (--eye, --target) or the automatic "
                    "one (--camera auto), not --camera " +
                    (o.camera.empty() ? std::string("0 (the file's first)") : o.camera);
                return false;
            }
            glm::dvec3 up;
            if (!ParseVec3(o.up, "--up", &up, error)) return false;
            if (!(glm::length(up) > 0.0)) {
                *error = "--up " + o.up + ": the up direction must not be zero";
                return false;
            }
            *camera = AutoCamera(scene, aspect, up);
            camera->source = "the automatic camera, --camera auto --up " + Vec3Text(up);
            return true;
        }
        return ChooseCamera(scene, o.camera, aspect, camera, error);
    }
    if (o.eye.empty() || o.target.empty()) {
        *error = std::string(o.eye.empty() ? "--target" : "--eye") + " needs " +
                 (o.eye.empty() ? "--eye" : "--target") + ": the command line's camera is both";
        return false;
    }
    if (!o.camera.empty()) {
        *error =
            "--camera " + o.camera + " and --eye/--target both choose the camera: give one of them";
        return false;
    }
    glm::dvec3 eye, target, up(0.0, 1.0, 0.0);
    if (!ParseVec3(o.eye, "--eye", &eye, error) || !ParseVec3(o.target, "--target", &target, error))
        return false;
    if (!o.up.empty() && !ParseVec3(o.up, "--up", &up, error)) return false;
    double fovy = 60.0;
    if (!o.fovy.empty()) {
        char* stop = nullptr;
        fovy = std::strtod(o.fovy.c_str(), &stop);
        if (*stop != '\0' || !(fovy > 0.0 && fovy < 180.0)) {
            *error = "--fovy " + o.fovy + ": expected degrees between 0 and 180 (exclusive)";
            return false;
        }
    }
    const glm::dvec3 forward = target - eye;
    if (!(glm::length(forward) > 0.0) || !std::isfinite(glm::length(forward))) {
        *error = "--eye " + o.eye + " --target " + o.target +
                 ": the camera needs a target apart from its eye";
        return false;
    }
    const glm::dvec3 side = glm::cross(glm::normalize(forward), up);
    if (!(glm::length(up) > 0.0) || !(glm::length(side) > 1e-6 * glm::length(up))) {
        *error = "--up " + Vec3Text(up) +
                 ": the up direction must not be zero or along the view "
                 "direction (--target minus --eye)";
        return false;
    }
    double nearPlane = 0.0, farPlane = 0.0;
    ClipPlanesAround(scene, eye, &nearPlane, &farPlane);
    *camera = LookAtCamera(eye, target, glm::normalize(up), glm::radians(fovy), aspect, nearPlane,
                           farPlane);
    camera->name = "command line";
    char degrees[32];
    std::snprintf(degrees, sizeof(degrees), "%.4g", fovy);
    camera->source = "--eye " + Vec3Text(eye) + " --target " + Vec3Text(target) + " --up " +
                     Vec3Text(up) + " --fovy " + degrees;
    return true;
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

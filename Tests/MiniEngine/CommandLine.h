// The main job's options and the pieces of the command line the two modes (headless, windowed)
// share: the -cvar split, the scene path, the camera choice and the engine's start-up options.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "GltfScene.h"
#include "MiniEngine.h"
#include "ViewCamera.h"

namespace hbao::mini {

struct MainOptions {
    std::string scene;                          // empty: the bundled courtyard
    bool allowFilesOutsideSceneFolder = false;  // GltfLoadOptions' field of the same name
    std::string camera;  // index, name or "auto"; empty: 0, or auto without cameras
    // A camera of the command line's own: --eye and --target ("x,y,z", world units), with --up
    // (default 0,1,0) and --fovy (vertical, degrees, default 60); empty: not given.
    std::string eye, target, up, fovy;
    bool listCameras = false;
    uint32_t width = 640, height = 360, frames = 1;
    bool framesGiven = false;  // --frames on the command line (the windowed mode then stops)
    std::string rhi = "vulkan";
    std::string gpu;
    double gpuTimeoutSeconds = 0.0;  // 0: DefaultGpuTimeoutSeconds of the frame
    std::vector<std::string> exec;
    std::string userConfig;
    std::string normals = "gbuffer";
    std::string outDir = "out";
    bool validation = false;
    bool window = false;
    std::string screenshot;
    std::vector<std::string> cvarArguments;  // "-cvar", "r.HBAO.Radius=2", ...
};

struct SplitArguments {
    std::vector<const char*> forCli;  // argv without the -cvar overrides
    std::vector<std::string> cvars;   // the overrides, as the plugin's ApplyCommandLine reads them
};
SplitArguments SplitCvarArguments(int argc, char** argv);

// The bundled courtyard: next to the executable's source tree (the build records where).
std::string BundledScenePath();

// Loads the scene or returns false with the loader's message.
bool LoadScene(const std::string& path, GltfScene* scene, std::string* error,
               const GltfLoadOptions& options = {});
// The loader's options the command line sets.
GltfLoadOptions MakeLoadOptions(const MainOptions& options);

// By index, by name or "auto"; false with a message listing the cameras when there is no such.
bool ChooseCamera(const GltfScene& scene, const std::string& choice, double aspect,
                  ViewCamera* camera, std::string* error);
// The camera the command line asks for: --eye and --target (with --up and --fovy) give one of its
// own; otherwise --camera as ChooseCamera takes it. False with a message naming the option.
bool ChooseCommandLineCamera(const GltfScene& scene, const MainOptions& options, double aspect,
                             ViewCamera* camera, std::string* error);
// --list-cameras: the file's cameras, the automatic one and the command line's, if given.
void PrintCameras(const GltfScene& scene, const MainOptions& options, double aspect);

EngineOptions MakeEngineOptions(const MainOptions& options, bool swapchain,
                                std::vector<const char*> instanceExtensions);
// Runs --exec commands through the plugin's console; false (and the reason on stderr) when one
// is refused, or when the plugin refused a -cvar override or a config line at start-up.
bool RunExecCommands(FrameEngine& engine, const std::vector<std::string>& commands);

// Prints the driver's messages (the validation layer's, or GL KHR_debug errors and warnings), if
// any, and says whether there were some (exit 3).
bool ReportValidationMessages(const FrameEngine& engine);

// The courtyard loaded into a new engine with the validation layer on and the plugin's info
// lines off: what the accuracy tests and tools start from.
std::unique_ptr<MiniEngine> StartEngineWithScene(const std::string& scenePath, GltfScene* scene,
                                                 bool validation);

int RunHeadless(const MainOptions& options);
int RunWindowed(const MainOptions& options);

}  // namespace hbao::mini

// The mini-engine's command line, the project's main job: loads a glTF scene, renders it with
// Vulkan (or OpenGL, --rhi gl), runs HBAO+ through the plugin's post-process stage and writes the
// AO, the AO over the lit image and debug views as PNG, with per-pass GPU timings.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "CommandLine.h"

using namespace hbao::mini;

int main(int argc, char** argv) {
    // Line by line even into a pipe or a file: the lines before a failure are what places it.
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    // -cvar overrides are the plugin's to read (ApplyCommandLine); CLI11 sees the rest.
    const SplitArguments split = SplitCvarArguments(argc, argv);
    CLI::App app{
        "HBAO+ mini-engine: renders a glTF scene with Vulkan or OpenGL and runs HBAO+ on it "
        "through the plugin"};
    MainOptions o;
    app.add_option("--scene", o.scene, "glTF 2.0 file (.gltf or .glb)")
        ->default_str("the bundled courtyard");
    app.add_flag("--allow-files-outside-scene-folder", o.allowFilesOutsideSceneFolder,
                 "let the scene's buffer and image uris name files outside its folder (../, "
                 "absolute paths, file: URIs, symbolic links out of it)");
    app.add_option("--camera", o.camera,
                   "a camera of the file, by index or name, or 'auto' to frame the scene")
        ->default_str("0, or auto when the file has none");
    app.add_option("--eye", o.eye,
                   "a camera of the command line's own: where it is, x,y,z in world units "
                   "(with --target; instead of --camera)");
    app.add_option("--target", o.target, "the point that camera looks at, x,y,z");
    app.add_option("--up", o.up, "that camera's up direction, x,y,z")->default_str("0,1,0");
    app.add_option("--fovy", o.fovy, "that camera's vertical field of view, degrees")
        ->default_str("60");
    app.add_flag("--list-cameras", o.listCameras,
                 "list the scene's cameras, the automatic one and the command line's, and exit");
    app.add_option("--width", o.width, "image width")->check(CLI::Range(1u, 16384u));
    app.add_option("--height", o.height, "image height")->check(CLI::Range(1u, 16384u));
    app.add_option("--frames", o.frames, "frames to render (timings are their median)")
        ->check(CLI::Range(1u, 100000u));
    app.add_option("--rhi", o.rhi,
                   "vulkan, or gl (a GL 4.5 context: headless through EGL, or the window's)")
        ->check(CLI::IsMember({"vulkan", "gl"}));
    app.add_option("--gpu", o.gpu, "use the Vulkan device whose name contains this");
    app.add_option("--gpu-timeout", o.gpuTimeoutSeconds,
                   "Vulkan: seconds a frame may keep the GPU busy before the run stops, reporting "
                   "it hung")
        ->default_str("60 plus 5 per megapixel")
        ->check(CLI::Range(0.001, 1e9));
    app.add_option("--exec", o.exec,
                   "a console command run after start-up, e.g. \"r.HBAO.Radius 2\" (repeatable)");
    app.add_option("--config", o.userConfig, "an ini file ([SystemSettings]) applied on top");
    app.add_option("--normals", o.normals,
                   "gbuffer: HBAO+ reads the renderer's normals; depth: it rebuilds them")
        ->check(CLI::IsMember({"gbuffer", "depth"}));
    app.add_option("--out", o.outDir, "folder for the PNG files");
    app.add_flag("--validation", o.validation,
                 "Khronos validation layer on; any warning or error fails the run");
    app.add_flag("--window", o.window, "open a window (GLFW) with a camera and a tuning panel");
    app.add_option("--screenshot", o.screenshot,
                   "windowed mode: save the window's last frame to this PNG");
    app.footer(
        "Console variables: -cvar r.HBAO.Radius=2 (repeatable), or --exec. "
        "Every r.HBAO.* variable is listed in README.md.");
    try {
        app.parse(static_cast<int>(split.forCli.size()), split.forCli.data());
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    o.cvarArguments = split.cvars;
    o.framesGiven = app.count("--frames") > 0;
    try {
        if (o.window) return RunWindowed(o);
        return RunHeadless(o);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
}

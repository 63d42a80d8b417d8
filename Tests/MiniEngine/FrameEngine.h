// What the main job and the scene tests drive, whatever the RHI: the mini-engine's side of the
// plugin (start-up with the command line, the log, the one post-process slot) and one frame of
// the scene at a time. MiniEngine renders with Vulkan, GLMiniEngine with OpenGL; both talk to
// HBAO+ only through the plugin.
#pragma once

#include <hbao_plugin/HBAOPlugin.h>

#include <string>
#include <vector>

#include "GltfScene.h"
#include "SceneRenderer.h"
#include "ViewCamera.h"

namespace hbao::mini {

struct FrameRequest {
    ViewCamera camera;
    uint32_t width = 640, height = 360;
    bool gbufferNormals = true;  // hand HBAO+ the G-buffer's normals; off: it rebuilds them
    bool composite = true;       // the frame's main view: AO multiplied over the lit image
    bool debugNormals = false;   // also HBAO+'s normals debug view
    bool readBack = false;
    bool readBackNormals = false;  // also the G-buffer's normals (the Vulkan engine only)
};

struct FrameResult {
    Result status;
    PassTimings timings;      // of the frame's last view (the composite when there is one)
    CoverageReport coverage;  // likewise
    FrameImages images;       // when readBack
};

struct PluginStartup {
    std::string descriptorPath;          // plugin.json
    std::string configDirectory;         // Config/
    std::string userConfig;              // an optional ini on top
    std::vector<std::string> arguments;  // the command line, for the plugin's -cvar overrides
    bool printInfo = true;               // the plugin's info lines on stdout
};

class FrameEngine : public plugin::EngineAdapter {
public:
    ~FrameEngine() override = default;

    virtual void LoadScene(const GltfScene& scene) = 0;
    virtual FrameResult RenderFrame(const FrameRequest& request) = 0;
    virtual std::string DeviceName() const = 0;
    // What the driver said that a test must not accept: the Vulkan validation layer's messages,
    // or GL KHR_debug errors and warnings.
    virtual std::vector<std::string> DriverMessages() const = 0;

    plugin::HBAOPlugin& Plugin() { return plugin_; }
    // The plugin's warning and error lines so far.
    const std::vector<std::string>& Problems() const { return problems_; }

    // plugin::EngineAdapter
    void RegisterPostProcessPass(plugin::InjectionPoint point, const char* passName) override;
    void Log(plugin::LogLevel level, const char* message) override;

protected:
    enum class FrameImage { AO, DebugNormals, Composite };
    // The frame's views, the same on every RHI: the AO alone, the normals debug view when asked,
    // then the main view, AO multiplied over the lit image. `view` (a VulkanView or a GLView)
    // holds the inputs; setOutput(view, image) points its output at that image's target.
    template <typename View, typename SetOutput>
    Result RenderViews(View view, const FrameRequest& request, SetOutput setOutput) {
        plugin_.BeginFrame();
        setOutput(view, FrameImage::AO);
        Result r = plugin_.RenderView(view);
        if (r && request.debugNormals) {
            plugin::ViewSettings debug = plugin_.Console().Snapshot();
            debug.debugView = RenderMask::DebugNormals;
            View debugView = view;
            debugView.settings = &debug;
            setOutput(debugView, FrameImage::DebugNormals);
            r = plugin_.RenderView(debugView);
        }
        if (r && request.composite) {
            view.output.desc.blendMode = BlendMode::MultiplyRGB;
            setOutput(view, FrameImage::Composite);
            r = plugin_.RenderView(view);
        }
        return r;
    }

    // Starts the plugin on this engine; the derived engine calls it once its device exists.
    // Throws std::runtime_error when the plugin refuses.
    void StartPlugin(const PluginStartup& startup);
    bool PassRegistered() const { return passRegistered_; }
    // The refusal of a frame asked for before a scene is loaded or the post-process pass is
    // registered.
    static Result NothingToRender();

    plugin::HBAOPlugin plugin_;

private:
    std::vector<std::string> arguments_;
    std::vector<const char*> argv_;
    std::vector<std::string> problems_;
    bool printInfo_ = true;
    bool passRegistered_ = false;
};

}  // namespace hbao::mini

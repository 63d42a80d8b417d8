// The plugin module: start-up (descriptor, config, command line, pass registration), one HBAO+
// context per RHI device created on first use, per-view rendering with the console variables'
// snapshot of the frame, and shut-down.
#pragma once

#include <hbao_plugin/ConsoleRegistry.h>
#include <hbao_plugin/EngineAdapter.h>
#include <hbao_plugin/PluginDescriptor.h>
#include <hbao_plugin/StartupStatus.h>

#include <string>

namespace hbao::plugin {

struct StartupOptions {
    std::string descriptorPath;   // plugin.json
    std::string configDirectory;  // holds DefaultHBAO.ini and HBAOQualityPresets.ini
    std::string userConfig;       // optional: an ini applied on top, [SystemSettings]
    int argc = 0;                 // the engine's command line, for -cvar overrides
    const char* const* argv = nullptr;
    uint32_t maxViewsPerFrame = 4;
    InjectionPoint injectionPoint = InjectionPoint::BeforeTonemap;
};

// One view of one frame on Vulkan: the command buffer to record into and the images as the
// library's Vulkan API describes them. A view without a depth image is skipped.
struct VulkanView {
    VkCommandBuffer commandBuffer = VK_NULL_HANDLE;
    vk::InputData input;
    vk::OutputData output;
    // A view rendered with other settings than the frame's snapshot (a debug viewport, a capture
    // with its own radius); null: the console variables' snapshot taken by BeginFrame.
    const ViewSettings* settings = nullptr;
};

// One view of one frame on OpenGL: the textures and the output framebuffer as the library's GL
// API describes them, with the engine's GL context current. A view without a depth texture is
// skipped.
struct GLView {
    gl::InputData input;
    gl::OutputData output;
    const ViewSettings* settings = nullptr;  // as VulkanView::settings
};

// One view of one frame on D3D12: the command list to record into (DIRECT; the plugin submits
// nothing) and the resources as the library's D3D12 API describes them, each in the state it
// declares. The command list is left with the plugin's heap, root signature and pipeline bound:
// the engine sets its own again. A view without a depth resource is skipped.
struct D3D12View {
    ID3D12GraphicsCommandList* commandList = nullptr;
    d3d12::InputData input;
    d3d12::OutputData output;
    const ViewSettings* settings = nullptr;  // as VulkanView::settings
};

// One view of one frame on D3D11: the device context to run on (immediate or deferred) and the
// views as the library's D3D11 API describes them. Every piece of state the call touches on that
// context is as it was afterwards. A view without a depth view is skipped.
struct D3D11View {
    ID3D11DeviceContext* deviceContext = nullptr;
    d3d11::InputData input;
    d3d11::OutputData output;
    const ViewSettings* settings = nullptr;  // as VulkanView::settings
};

class HBAOPlugin {
public:
    HBAOPlugin() = default;
    ~HBAOPlugin();
    HBAOPlugin(const HBAOPlugin&) = delete;
    HBAOPlugin& operator=(const HBAOPlugin&) = delete;

    // Refuses to start (and says why through the adapter's log) when the descriptor is broken
    // or incompatible, the engine's RHI is not one the descriptor lists or has no backend yet.
    StartupResult StartUp(EngineAdapter& engine, const StartupOptions& options);
    // Releases the context of the engine's RHI: the GPU must have finished every view recorded.
    void ShutDown();
    bool Started() const { return engine_ != nullptr; }

    ConsoleRegistry& Console() { return console_; }

    // Takes the console variables' snapshot every view of this frame renders with.
    void BeginFrame();
    // That snapshot (the one StartUp took, before the first BeginFrame).
    const ViewSettings& FrameSettings() const { return frame_; }
    // Records HBAO+ for one view. Skips (Ok) when r.HBAO.Enable is off or the view has no depth.
    Result RenderView(const VulkanView& view);
    // The same on OpenGL; every piece of GL state it touches is as it was afterwards.
    Result RenderView(const GLView& view);
    // The same on D3D11.
    Result RenderView(const D3D11View& view);
    // The same on D3D12.
    Result RenderView(const D3D12View& view);

    const vk::Context* VulkanContext() const { return vulkan_; }
    const gl::Context* GLContext() const { return gl_; }
    const d3d11::Context* D3D11Context() const { return d3d11_; }
    const d3d12::Context* D3D12Context() const { return d3d12_; }
    // The per-pass GPU times of the newest view whose results are ready, without waiting;
    // timings->valid is false when none is or the engine's device did not enable timestamps.
    Result GetTimings(PassTimings* timings);
    // The coverage of the newest view whose counts are ready (CoverageReport): how much of it is
    // sky and how much out of reach of the radius. coverage->valid is false when none is.
    Result GetCoverage(CoverageReport* coverage);

private:
    EngineAdapter* engine_ = nullptr;
    Rhi rhi_ = Rhi::Vulkan;
    PluginDescriptor descriptor_;
    StartupOptions options_;
    ConsoleRegistry console_;
    ViewSettings frame_;
    vk::Context* vulkan_ = nullptr;
    bool vulkanFailed_ = false;
    gl::Context* gl_ = nullptr;
    bool glFailed_ = false;
    d3d11::Context* d3d11_ = nullptr;
    bool d3d11Failed_ = false;
    d3d12::Context* d3d12_ = nullptr;
    bool d3d12Failed_ = false;
    // Logs a failed call of the context (its status and detail) and returns it as it is.
    Result LogFailure(const Result& r) const;
    // The context of the engine's RHI is made by `create` on the first view and kept (its
    // size-dependent state lives inside it); a creation that failed is logged once and not tried
    // again.
    template <typename Create>
    Result ContextOnFirstUse(bool made, bool* failed, Status failure, Create create);
    uint32_t CallsInFlight(uint32_t framesInFlight) const;
    // After a view: the context's newest coverage report, if it is new. When most covered pixels
    // are out of reach of every sample (their AO is 1), a warning names r.HBAO.Radius and the
    // engine's metres-to-view-units factor; it is logged once, and again only after the AO has
    // reached most pixels in between (an Info line says when it does). The state follows the
    // newest report of any view.
    void ReportCoverage(ContextBase& context, const ViewSettings& settings,
                        float metersToViewSpaceUnits);
    uint64_t coverageCallsSeen_ = 0;  // reports of calls before this one are old
    bool outOfReachWarned_ = false;
    // The checks and snapshot every RenderView starts with; null: skip the view (with *refusal
    // Ok) or refuse it (with the reason).
    const ViewSettings* ViewToRender(const ViewSettings* override, bool hasDepth, Rhi rhi,
                                     Result* refusal) const;
};

}  // namespace hbao::plugin

// What an engine implements to host the plugin: which RHI it renders with and that RHI's device,
// where the plugin's post-process pass goes, and where log lines go. Kept small on purpose; the
// per-view data comes with each RenderView call (HBAOPlugin.h).
#pragma once

#include <hbao/D3D11.h>
#include <hbao/D3D12.h>
#include <hbao/GL.h>
#include <hbao/Vulkan.h>

namespace hbao::plugin {

enum class Rhi { Vulkan, OpenGL, D3D11, D3D12 };
const char* RhiName(Rhi rhi);

// Where in the engine's frame the AO pass runs (the engine maps these to its own stages).
enum class InjectionPoint {
    AfterOpaqueBeforeLighting,  // AO feeds the lighting (ambient term)
    BeforeTonemap,              // AO multiplied over the lit HDR image
};

enum class LogLevel { Info, Warning, Error };

struct VulkanDevice {
    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    uint32_t queueFamilyIndex = 0;
    const VkAllocationCallbacks* allocationCallbacks = nullptr;
    VkPipelineCache pipelineCache = VK_NULL_HANDLE;
    uint32_t framesInFlight = 2;  // with views per frame, sizes the context's constant ring
    // Per-pass GPU timings (HBAOPlugin::GetTimings); needs timestampValidBits on the queue family.
    bool enableTimestamps = false;
};

// The engine's GL context: how the plugin gets the GL entry points (the library links no GL
// loader). The context must be current on the thread that calls RenderView, which is where the
// plugin creates its HBAO+ context on first use.
struct GLDevice {
    gl::GetProcAddressFunction getProcAddress = nullptr;
    void* user = nullptr;
    uint32_t framesInFlight = 2;  // with views per frame, sizes the timestamp query ring
    bool enableTimestamps = false;
};

// The engine's D3D12 device and the descriptor ranges it lends the plugin's context for as long
// as the plugin runs. They are sized for PluginCallsInFlight(framesInFlight, maxViewsPerFrame)
// calls: d3d12::CbvSrvUavDescriptorCount and d3d12::RenderTargetViewCount of it (the RTV range may
// be empty when every output comes with its own render target view).
struct D3D12Device {
    ID3D12Device* device = nullptr;
    // The queue the engine's command lists run on: only read, for its timestamp frequency.
    ID3D12CommandQueue* commandQueue = nullptr;
    uint32_t nodeMask = 1;
    d3d12::DescriptorHeapRange shaderVisibleCbvSrvUav;
    d3d12::DescriptorHeapRange renderTargetViews;
    uint32_t framesInFlight = 2;
    bool enableTimestamps = false;  // needs commandQueue
};

// The engine's D3D11 device (feature level 11_0 or above). Each view names the device context
// to run on (D3D11View); the plugin's context saves and restores the state it touches there.
struct D3D11Device {
    ID3D11Device* device = nullptr;
    uint32_t framesInFlight = 2;  // with views per frame, sizes the timestamp and coverage rings
    bool enableTimestamps = false;
};

// How many HBAO+ calls the plugin's context keeps apart (its ring of constants, descriptors and
// timestamps): every view of every frame the GPU may still be running.
inline uint32_t PluginCallsInFlight(uint32_t framesInFlight, uint32_t maxViewsPerFrame) {
    const uint32_t calls = framesInFlight * maxViewsPerFrame;
    return calls > 0 ? calls : 1;
}

class EngineAdapter {
public:
    virtual ~EngineAdapter() = default;
    virtual Rhi GetRhi() const = 0;
    // The device of the engine's RHI; only the one GetRhi() names is asked for.
    virtual const VulkanDevice* GetVulkanDevice() const { return nullptr; }
    virtual const GLDevice* GetGLDevice() const { return nullptr; }
    virtual const D3D11Device* GetD3D11Device() const { return nullptr; }
    virtual const D3D12Device* GetD3D12Device() const { return nullptr; }
    // Called once at start-up: the engine schedules the plugin's RenderView calls there.
    virtual void RegisterPostProcessPass(InjectionPoint point, const char* passName) = 0;
    virtual void Log(LogLevel level, const char* message) = 0;
};

}  // namespace hbao::plugin

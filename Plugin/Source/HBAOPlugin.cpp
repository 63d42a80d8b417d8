#include <hbao/ParameterRanges.h>
#include <hbao_plugin/ConfigFile.h>
#include <hbao_plugin/ConsoleCommands.h>
#include <hbao_plugin/HBAOPlugin.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <string_view>

#include "PluginResult.h"

namespace hbao::plugin {

const char* RhiName(Rhi rhi) {
    switch (rhi) {
        case Rhi::Vulkan:
            return "Vulkan";
        case Rhi::OpenGL:
            return "OpenGL";
        case Rhi::D3D11:
            return "D3D11";
        case Rhi::D3D12:
            return "D3D12";
    }
    return "unknown";
}

namespace {

// The platform plugin.json's modules must list, with the engine's RHI, for the plugin to start.
#ifdef _WIN32
constexpr const char* kPlatform = "Windows";
#else
constexpr const char* kPlatform = "Linux";
#endif

bool BackendBuilt(Rhi rhi) {
    switch (rhi) {
        case Rhi::Vulkan:
            return HBAO_PLUGIN_VULKAN != 0;
        case Rhi::OpenGL:
            return true;
        case Rhi::D3D12:
            return HBAO_PLUGIN_D3D12 != 0;
        case Rhi::D3D11:
            return HBAO_PLUGIN_D3D11 != 0;
    }
    return false;
}

const char* ViewTypeName(Rhi rhi) {
    switch (rhi) {
        case Rhi::Vulkan:
            return "VulkanView";
        case Rhi::OpenGL:
            return "GLView";
        case Rhi::D3D12:
            return "D3D12View";
        case Rhi::D3D11:
            return "D3D11View";
    }
    return "unknown";
}

}  // namespace

HBAOPlugin::~HBAOPlugin() {
    ShutDown();
}

StartupResult HBAOPlugin::StartUp(EngineAdapter& engine, const StartupOptions& options) {
    if (engine_ != nullptr) return {StartupStatus::AlreadyStarted, "the plugin is already started"};
    const auto refuse = [&engine](StartupStatus status, const std::string& why) {
        engine.Log(LogLevel::Error, ("HBAO+ does not start: " + why).c_str());
        return StartupResult{status, why};
    };
    const DescriptorResult descriptor = LoadPluginDescriptor(options.descriptorPath, &descriptor_);
    if (!descriptor.ok) return refuse(StartupStatus::InvalidPluginDescriptor, descriptor.message);
    const Rhi rhi = engine.GetRhi();
    const bool listed = std::any_of(
        descriptor_.modules.begin(), descriptor_.modules.end(), [rhi](const PluginModule& m) {
            return std::find(m.rhis.begin(), m.rhis.end(), RhiName(rhi)) != m.rhis.end() &&
                   std::find(m.platforms.begin(), m.platforms.end(), kPlatform) !=
                       m.platforms.end();
        });
    if (!listed) {
        return refuse(StartupStatus::RhiNotListed, std::string("the engine renders with ") +
                                                       RhiName(rhi) + " on " + kPlatform +
                                                       ", which no module of plugin.json lists");
    }
    if (!BackendBuilt(rhi)) {
        return refuse(StartupStatus::BackendNotBuilt,
                      std::string("the ") + RhiName(rhi) + " backend is not in this build");
    }
    if (rhi == Rhi::Vulkan && engine.GetVulkanDevice() == nullptr) {
        return refuse(StartupStatus::MissingEngineDevice, "the engine gave no Vulkan device");
    }
    if (rhi == Rhi::OpenGL &&
        (engine.GetGLDevice() == nullptr || engine.GetGLDevice()->getProcAddress == nullptr)) {
        return refuse(StartupStatus::MissingEngineDevice,
                      "the engine gave no GL device (GetGLDevice()->getProcAddress)");
    }
    if (rhi == Rhi::D3D11 &&
        (engine.GetD3D11Device() == nullptr || engine.GetD3D11Device()->device == nullptr)) {
        return refuse(StartupStatus::MissingEngineDevice,
                      "the engine gave no D3D11 device (GetD3D11Device()->device)");
    }
    if (rhi == Rhi::D3D12 &&
        (engine.GetD3D12Device() == nullptr || engine.GetD3D12Device()->device == nullptr)) {
        return refuse(StartupStatus::MissingEngineDevice,
                      "the engine gave no D3D12 device (GetD3D12Device()->device)");
    }

    // Defaults, then presets, then the user's file, then the command line: each source with its
    // priority, so the order of arrival does not matter.
    const auto report = [&engine](const LoadReport& r) {
        for (const std::string& problem : r.problems)
            engine.Log(LogLevel::Warning, problem.c_str());
    };
    report(LoadConfigFile(console_, options.configDirectory + "/DefaultHBAO.ini", "SystemSettings",
                          SetBy::Default));
    report(LoadQualityPresets(console_, options.configDirectory + "/HBAOQualityPresets.ini"));
    if (!options.userConfig.empty()) {
        report(LoadConfigFile(console_, options.userConfig, "SystemSettings", SetBy::ConfigFile));
    }
    for (const CommandResult& r : ApplyCommandLine(console_, options.argc, options.argv)) {
        if (!r.ok) engine.Log(LogLevel::Warning, r.output.c_str());
    }
    engine_ = &engine;
    rhi_ = rhi;
    options_ = options;
    frame_ = console_.Snapshot();
    engine.RegisterPostProcessPass(options.injectionPoint, "HBAO+");
    engine.Log(LogLevel::Info,
               ("HBAO+ " + std::to_string(descriptor_.versionMajor) + "." +
                std::to_string(descriptor_.versionMinor) + "." +
                std::to_string(descriptor_.versionPatch) + " started on " + RhiName(rhi))
                   .c_str());
    return {};
}

void HBAOPlugin::ShutDown() {
#if HBAO_PLUGIN_VULKAN
    if (vulkan_ != nullptr) vulkan_->Release();
#endif
    vulkan_ = nullptr;
    vulkanFailed_ = false;
    if (gl_ != nullptr) {
        gl_->Release();  // needs the engine's GL context current, as RenderView does
        gl_ = nullptr;
    }
    glFailed_ = false;
#if HBAO_PLUGIN_D3D11
    if (d3d11_ != nullptr) d3d11_->Release();
#endif
    d3d11_ = nullptr;
    d3d11Failed_ = false;
#if HBAO_PLUGIN_D3D12
    if (d3d12_ != nullptr) d3d12_->Release();
#endif
    d3d12_ = nullptr;
    d3d12Failed_ = false;
    if (engine_ != nullptr) engine_->Log(LogLevel::Info, "HBAO+ shut down");
    engine_ = nullptr;
}

void HBAOPlugin::BeginFrame() {
    frame_ = console_.Snapshot();
}

const ViewSettings* HBAOPlugin::ViewToRender(const ViewSettings* override, bool hasDepth, Rhi rhi,
                                             Result* refusal) const {
    *refusal = Success();
    if (engine_ == nullptr) {
        *refusal = Fail(Status::NullArgument, "the plugin is not started");
        return nullptr;
    }
    if (rhi != rhi_) {
        *refusal = Fail(Status::InvalidEnumValue,
                        "a %s view, but the engine renders with %s: call RenderView with a "
                        "%s view",
                        RhiName(rhi), RhiName(rhi_), ViewTypeName(rhi_));
        return nullptr;
    }
    const ViewSettings& settings = override != nullptr ? *override : frame_;
    return settings.enable && hasDepth ? &settings : nullptr;
}

namespace {

// A refusal names the field of Parameters ("parameters.radius = ..."); a user of the plugin set
// it as a console variable, which the log names too.
std::string ConsoleNameOfField(std::string_view detail) {
    for (const ParameterRange& range : ParameterRanges()) {
        const std::string_view path = range.path;
        if (detail.substr(0, path.size()) != path) continue;
        if (detail.size() > path.size() && detail[path.size()] != ' ') continue;
        if (const ConsoleVariable* v = FindConsoleVariable(range.id))
            return std::string(" (console variable ") + v->name + ")";
    }
    return {};
}

}  // namespace

Result HBAOPlugin::LogFailure(const Result& r) const {
    if (!r) {
        engine_->Log(LogLevel::Error, (std::string("HBAO+: ") + StatusName(r.status) + ": " +
                                       r.detail + ConsoleNameOfField(r.detail))
                                          .c_str());
    }
    return r;
}

template <typename Create>
Result HBAOPlugin::ContextOnFirstUse(bool made, bool* failed, Status failure, Create create) {
    if (made) return Success();
    if (*failed) return Fail(failure, "context creation failed");
    const Result r = create();
    *failed = !r;
    return LogFailure(r);
}

void HBAOPlugin::ReportCoverage(ContextBase& context, const ViewSettings& settings,
                                float metersToViewSpaceUnits) {
    CoverageReport coverage;
    if (!context.GetCoverage(&coverage) || !coverage.valid || coverage.call < coverageCallsSeen_)
        return;
    coverageCallsSeen_ = coverage.call + 1;
    const double share = coverage.OutOfReachShare();
    const bool mostlyOutOfReach = coverage.coveredPixels > 0 && share > 0.5;
    if (mostlyOutOfReach == outOfReachWarned_) return;
    outOfReachWarned_ = mostlyOutOfReach;
    char line[640];
    if (mostlyOutOfReach) {
        std::snprintf(line, sizeof(line),
                      "HBAO+: %.0f %% of the covered pixels are out of reach of every sample, so "
                      "their AO is 1: r.HBAO.Radius %g (metres) times the engine's "
                      "input.depth.metersToViewSpaceUnits %g is a radius that projects to under "
                      "one slice texel (4 pixels) at their depth. Raise r.HBAO.Radius, or give "
                      "metersToViewSpaceUnits the scene's view-space units per metre",
                      100.0 * share, static_cast<double>(settings.parameters.radius),
                      static_cast<double>(metersToViewSpaceUnits));
        engine_->Log(LogLevel::Warning, line);
    } else {
        std::snprintf(line, sizeof(line),
                      "HBAO+: the AO reaches most covered pixels again (%.0f %% out of reach)",
                      100.0 * share);
        engine_->Log(LogLevel::Info, line);
    }
}

uint32_t HBAOPlugin::CallsInFlight(uint32_t framesInFlight) const {
    return PluginCallsInFlight(framesInFlight, options_.maxViewsPerFrame);
}

Result HBAOPlugin::RenderView(const GLView& view) {
    Result refusal;
    const ViewSettings* settings =
        ViewToRender(view.settings, view.input.depthTexture.name != 0, Rhi::OpenGL, &refusal);
    if (settings == nullptr) return refusal;
    const Result made = ContextOnFirstUse(gl_ != nullptr, &glFailed_, Status::GLCallFailed, [&] {
        const GLDevice& d = *engine_->GetGLDevice();
        gl::ContextCreateInfo info;
        info.getProcAddress = d.getProcAddress;
        info.user = d.user;
        info.maxCallsInFlight = CallsInFlight(d.framesInFlight);
        info.enableTimestamps = d.enableTimestamps;
        return gl::CreateContext(info, &gl_);
    });
    if (!made) return made;
    gl::OutputData output = view.output;
    output.desc.renderMask = settings->debugView;
    const Result rendered = LogFailure(gl_->RenderAO(view.input, settings->parameters, output));
    if (rendered) ReportCoverage(*gl_, *settings, view.input.depth.metersToViewSpaceUnits);
    return rendered;
}

Result HBAOPlugin::RenderView(const VulkanView& view) {
    Result refusal;
    const ViewSettings* settings = ViewToRender(
        view.settings, view.input.depthTexture.view != VK_NULL_HANDLE, Rhi::Vulkan, &refusal);
    if (settings == nullptr) return refusal;
#if HBAO_PLUGIN_VULKAN
    const Result made =
        ContextOnFirstUse(vulkan_ != nullptr, &vulkanFailed_, Status::VulkanCallFailed, [&] {
            const VulkanDevice& d = *engine_->GetVulkanDevice();
            vk::ContextCreateInfo info;
            info.instance = d.instance;
            info.physicalDevice = d.physicalDevice;
            info.device = d.device;
            info.queueFamilyIndex = d.queueFamilyIndex;
            info.allocationCallbacks = d.allocationCallbacks;
            info.pipelineCache = d.pipelineCache;
            info.maxCallsInFlight = CallsInFlight(d.framesInFlight);
            info.enableTimestamps = d.enableTimestamps;
            return vk::CreateContext(info, &vulkan_);
        });
    if (!made) return made;
    vk::OutputData output = view.output;
    output.desc.renderMask = settings->debugView;
    const Result rendered =
        LogFailure(vulkan_->RenderAO(view.commandBuffer, view.input, settings->parameters, output));
    if (rendered) ReportCoverage(*vulkan_, *settings, view.input.depth.metersToViewSpaceUnits);
    return rendered;
#else
    return Fail(Status::VulkanCallFailed, "the Vulkan backend is not in this build");
#endif
}

Result HBAOPlugin::RenderView(const D3D11View& view) {
    Result refusal;
    const ViewSettings* settings = ViewToRender(
        view.settings, view.input.depthTexture.shaderResourceView != nullptr, Rhi::D3D11, &refusal);
    if (settings == nullptr) return refusal;
#if HBAO_PLUGIN_D3D11
    const Result made =
        ContextOnFirstUse(d3d11_ != nullptr, &d3d11Failed_, Status::D3DCallFailed, [&] {
            const D3D11Device& d = *engine_->GetD3D11Device();
            d3d11::ContextCreateInfo info;
            info.device = d.device;
            info.maxCallsInFlight = CallsInFlight(d.framesInFlight);
            info.enableTimestamps = d.enableTimestamps;
            return d3d11::CreateContext(info, &d3d11_);
        });
    if (!made) return made;
    d3d11::OutputData output = view.output;
    output.desc.renderMask = settings->debugView;
    const Result rendered =
        LogFailure(d3d11_->RenderAO(view.deviceContext, view.input, settings->parameters, output));
    if (rendered) ReportCoverage(*d3d11_, *settings, view.input.depth.metersToViewSpaceUnits);
    return rendered;
#else
    return Fail(Status::D3DCallFailed, "the D3D11 backend is not in this build");
#endif
}

Result HBAOPlugin::RenderView(const D3D12View& view) {
    Result refusal;
    const ViewSettings* settings = ViewToRender(
        view.settings, view.input.depthTexture.resource != nullptr, Rhi::D3D12, &refusal);
    if (settings == nullptr) return refusal;
#if HBAO_PLUGIN_D3D12
    const Result made =
        ContextOnFirstUse(d3d12_ != nullptr, &d3d12Failed_, Status::D3DCallFailed, [&] {
            const D3D12Device& d = *engine_->GetD3D12Device();
            d3d12::ContextCreateInfo info;
            info.device = d.device;
            info.nodeMask = d.nodeMask;
            info.shaderVisibleCbvSrvUav = d.shaderVisibleCbvSrvUav;
            info.renderTargetViews = d.renderTargetViews;
            info.maxCallsInFlight = CallsInFlight(d.framesInFlight);
            info.enableTimestamps = d.enableTimestamps;
            info.timestampQueue = d.commandQueue;
            return d3d12::CreateContext(info, &d3d12_);
        });
    if (!made) return made;
    d3d12::OutputData output = view.output;
    output.desc.renderMask = settings->debugView;
    const Result rendered =
        LogFailure(d3d12_->RenderAO(view.commandList, view.input, settings->parameters, output));
    if (rendered) ReportCoverage(*d3d12_, *settings, view.input.depth.metersToViewSpaceUnits);
    return rendered;
#else
    return Fail(Status::D3DCallFailed, "the D3D12 backend is not in this build");
#endif
}

Result HBAOPlugin::GetTimings(PassTimings* timings) {
    if (timings == nullptr) return Fail(Status::NullArgument, "timings is null");
#if HBAO_PLUGIN_VULKAN
    if (vulkan_ != nullptr) return vulkan_->GetTimings(timings);
#endif
    if (gl_ != nullptr) return gl_->GetTimings(timings);
#if HBAO_PLUGIN_D3D11
    if (d3d11_ != nullptr) return d3d11_->GetTimings(timings);
#endif
#if HBAO_PLUGIN_D3D12
    if (d3d12_ != nullptr) return d3d12_->GetTimings(timings);
#endif
    *timings = PassTimings{};
    return Success();
}

Result HBAOPlugin::GetCoverage(CoverageReport* coverage) {
    if (coverage == nullptr) return Fail(Status::NullArgument, "coverage is null");
#if HBAO_PLUGIN_VULKAN
    if (vulkan_ != nullptr) return vulkan_->GetCoverage(coverage);
#endif
    if (gl_ != nullptr) return gl_->GetCoverage(coverage);
#if HBAO_PLUGIN_D3D11
    if (d3d11_ != nullptr) return d3d11_->GetCoverage(coverage);
#endif
#if HBAO_PLUGIN_D3D12
    if (d3d12_ != nullptr) return d3d12_->GetCoverage(coverage);
#endif
    *coverage = CoverageReport{};
    return Success();
}

}  // namespace hbao::plugin

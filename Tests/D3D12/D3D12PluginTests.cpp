// The plugin on D3D12, driven by a small test engine on the D3D12 test device (vkd3d over lavapipe
// with the validation layer on Linux; d3d12.dll under wine in the Windows build): start-up with
// the engine's device and lent descriptor ranges, two views a frame equal to the library's own
// output, a console change that changes the picture, a resize, a disabled stage that leaves the
// output alone, a view of another RHI refused, timings, and shut-down with every D3D12 object of
// the plugin released.
#include <gtest/gtest.h>
#include <hbao_plugin/ConsoleCommands.h>
#include <hbao_plugin/HBAOPlugin.h>

#include <memory>
#include <string>
#include <vector>

#include "D3D12TestDevice.h"
#include "ProceduralScene.h"

namespace hbao::testing {
namespace {

using plugin::HBAOPlugin;

constexpr uint32_t kFramesInFlight = 2;

class D3D12TestEngine : public plugin::EngineAdapter {
public:
    // Lends ranges for the calls the plugin keeps apart with the start-up options' views a frame.
    D3D12TestEngine(D3D12TestDevice& d, const plugin::StartupOptions& options, bool timestamps)
        : heaps_(d.Device(),
                 plugin::PluginCallsInFlight(kFramesInFlight, options.maxViewsPerFrame)) {
        const d3d12::ContextCreateInfo lent = heaps_.Info();
        device_.device = d.Device();
        device_.commandQueue = d.Queue();
        device_.shaderVisibleCbvSrvUav = lent.shaderVisibleCbvSrvUav;
        device_.renderTargetViews = lent.renderTargetViews;
        device_.framesInFlight = kFramesInFlight;
        device_.enableTimestamps = timestamps;
    }
    plugin::Rhi GetRhi() const override { return plugin::Rhi::D3D12; }
    const plugin::D3D12Device* GetD3D12Device() const override { return &device_; }
    void RegisterPostProcessPass(plugin::InjectionPoint, const char* name) override {
        registered.push_back(name);
    }
    void Log(plugin::LogLevel, const char* message) override { log.push_back(message); }
    plugin::D3D12Device& device() { return device_; }
    std::vector<std::string> registered, log;

private:
    D3D12LentHeaps heaps_;
    plugin::D3D12Device device_;
};

plugin::StartupOptions Options() {
    plugin::StartupOptions o;
    o.descriptorPath = HBAO_PLUGIN_DESCRIPTOR;
    o.configDirectory = HBAO_CONFIG_DIR;
    return o;
}

// One view's resources: the courtyard's depth (R32F, a shader resource) and an RGBA32F output
// cleared to grey, which the compute passes write where the runtime loads RGBA32F from typed UAVs
// and the graphics composite writes otherwise (through the engine's lent RTV range).
struct View {
    D3D12TestTexture depth, out;
    uint32_t width = 0, height = 0;
    scenes::Camera camera;

    View(D3D12TestDevice& d, uint32_t w, uint32_t h)
        : width(w),
          height(h),
          camera(scenes::LookAt(scenes::Convention::D3D, {-2, 3, -6}, {0, 1, 4}, 60, double(w) / h,
                                0.1, 100)) {
        const auto scene = scenes::Render(scenes::Courtyard(), camera, {w, h, 1, 0.0f, 1.0f});
        depth = d.MakeTexture(DXGI_FORMAT_R32_FLOAT, w, h, 1, 1, D3D12_RESOURCE_FLAG_NONE);
        d.Upload(depth, scene.hardwareDepth.texels.data());
        d.Transition(depth, D3D12_RESOURCE_STATE_NON_PIXEL_SHADER_RESOURCE);
        out = d.MakeTexture(
            DXGI_FORMAT_R32G32B32A32_FLOAT, w, h, 1, 1,
            D3D12_RESOURCE_FLAG_ALLOW_RENDER_TARGET | D3D12_RESOURCE_FLAG_ALLOW_UNORDERED_ACCESS);
        Clear(d);
    }
    void Clear(D3D12TestDevice& d) {
        const float grey[4] = {0.5f, 0.5f, 0.5f, 1.0f};
        d.Clear(out, grey);
    }
    plugin::D3D12View Describe(ID3D12GraphicsCommandList* list) const {
        plugin::D3D12View v;
        v.commandList = list;
        v.input.depth.projection = scenes::ToProjection(camera);
        v.input.depthTexture = {depth.resource.Get(), {}, depth.state, {width, height, 1}};
        v.output.target.resource = out.resource.Get();
        v.output.target.state = out.state;
        v.output.target.info = {width, height, 1};
        return v;
    }
    std::vector<float> Red(D3D12TestDevice& d) {
        const std::vector<float> rgba = d.Read(out, 0);
        std::vector<float> red;
        for (size_t i = 0; i < rgba.size(); i += 4)
            red.push_back(rgba[i]);
        return red;
    }
};

void ExpectNoValidationMessages(D3D12TestDevice& d) {
    for (const std::string& m : d.TakeMessages())
        ADD_FAILURE() << "validation: " << m;
}

int Occluded(const std::vector<float>& red) {
    int n = 0;
    for (float v : red)
        n += v < 0.9f;  // the AO overwrites the grey
    return n;
}

TEST(D3D12Plugin, StartTwoViewsConsoleChangeResizeDisableAndShutDown) {
    D3D12TestDevice& d = ProcessD3D12TestDevice();
    ASSERT_TRUE(d.ok()) << d.error();
    plugin::StartupOptions options = Options();
    const char* argv[] = {"engine", "-cvar", "r.HBAO.Radius=2.5"};
    options.argc = 3;
    options.argv = argv;
    D3D12TestEngine engine(d, options, /*timestamps=*/true);
    // Every D3D12 object holds a reference on the device: what is alive before start-up (the
    // engine's heaps, the views' resources) is what must be alive after shut-down.
    View a(d, 96, 64), b(d, 64, 40), c(d, 80, 56);
    const unsigned long referencesBefore = d.DeviceReferences();
    HBAOPlugin plugin;
    const plugin::StartupResult started = plugin.StartUp(engine, options);
    ASSERT_TRUE(started.Ok()) << started.detail;
    ASSERT_FALSE(engine.log.empty());
    EXPECT_NE(engine.log.back().find("started on D3D12"), std::string::npos) << engine.log.back();
    EXPECT_EQ(engine.registered, (std::vector<std::string>{"HBAO+"}));
    EXPECT_EQ(plugin.D3D12Context(), nullptr) << "the context is made on first use";

    const auto frame = [&](std::vector<View*> views) {
        plugin.BeginFrame();
        for (View* v : views) {
            const Result r = plugin.RenderView(v->Describe(d.List()));
            ASSERT_TRUE(r.Ok()) << r.detail;
        }
        d.Submit();
    };
    frame({&a, &b});  // two views in one frame
    ASSERT_NE(plugin.D3D12Context(), nullptr);
    const std::vector<float> first = a.Red(d);
    EXPECT_GT(Occluded(first), 50) << "the view got AO";
    EXPECT_GT(Occluded(b.Red(d)), 20) << "the second view got AO";

    // The plugin renders what the library renders with the console's parameters.
    {
        D3D12LentHeaps heaps(d.Device(), 1);
        d3d12::Context* direct = nullptr;
        ASSERT_TRUE(d3d12::CreateContext(heaps.Info(), &direct).Ok());
        a.Clear(d);
        const plugin::D3D12View v = a.Describe(d.List());
        const Parameters p = plugin.Console().Snapshot().parameters;
        ASSERT_TRUE(direct->RenderAO(d.List(), v.input, p, v.output).Ok());
        d.Submit();
        EXPECT_EQ(a.Red(d), first) << "the plugin's view differs from the library's own output";
        direct->Release();
    }

    // Steady state: a repeated frame makes no D3D12 object and no target.
    const ContextStatistics afterTwoViews = plugin.D3D12Context()->GetStatistics();
    const unsigned long referencesRunning = d.DeviceReferences();
    frame({&a, &b});
    EXPECT_EQ(plugin.D3D12Context()->GetStatistics().imagesCreated, afterTwoViews.imagesCreated);
    EXPECT_EQ(d.DeviceReferences(), referencesRunning) << "a repeated frame made a D3D12 object";

    // A console change from another part of the engine is picked up at the next frame.
    ASSERT_TRUE(
        plugin::ExecuteCommand(plugin.Console(), "r.HBAO.Radius 0.5", plugin::SetBy::Console).ok);
    a.Clear(d);
    frame({&a});
    const std::vector<float> smaller = a.Red(d);
    double changed = 0.0;
    for (size_t i = 0; i < first.size(); ++i)
        changed += std::abs(first[i] - smaller[i]);
    EXPECT_GT(changed, 1.0) << "a smaller radius changes the picture";

    // A resize: the new size's targets are made once.
    frame({&c, &b});
    const ContextStatistics resized = plugin.D3D12Context()->GetStatistics();
    EXPECT_GT(resized.imagesCreated, afterTwoViews.imagesCreated);
    int written = 0;
    for (float v : c.Red(d))
        written += v != 0.5f;
    EXPECT_EQ(written, int(c.width * c.height)) << "the resized view got AO everywhere";
    frame({&c, &b});
    EXPECT_EQ(plugin.D3D12Context()->GetStatistics().imagesCreated, resized.imagesCreated);

    // The newest view's pass times, once the GPU ran it.
    PassTimings timings;
    ASSERT_TRUE(plugin.GetTimings(&timings).Ok());
    EXPECT_TRUE(timings.valid);
    EXPECT_GT(timings.totalMilliseconds, 0.0);

    // Disabled: the stage is skipped and the output keeps its clear colour.
    ASSERT_TRUE(plugin.Console().Set("r.HBAO.Enable", "0", plugin::SetBy::Console).ok);
    a.Clear(d);
    frame({&a});
    for (float v : a.Red(d))
        ASSERT_EQ(v, 0.5f) << "a disabled stage wrote the output";

    // A Vulkan view on a D3D12 engine is refused, naming what to call instead.
    const Result refused = plugin.RenderView(plugin::VulkanView{});
    EXPECT_EQ(refused.status, Status::InvalidEnumValue);
    EXPECT_NE(std::string(refused.detail)
                  .find("renders with D3D12: call RenderView with a "
                        "D3D12View"),
              std::string::npos)
        << refused.detail;

    plugin.ShutDown();
    EXPECT_EQ(plugin.D3D12Context(), nullptr);
    EXPECT_FALSE(plugin.Started());
    EXPECT_EQ(d.DeviceReferences(), referencesBefore)
        << "objects of the plugin's context are still alive after shut-down";
    ExpectNoValidationMessages(d);
}

TEST(D3D12Plugin, RefusesToStartWithoutAD3D12Device) {
    D3D12TestDevice& d = ProcessD3D12TestDevice();
    ASSERT_TRUE(d.ok()) << d.error();
    D3D12TestEngine engine(d, Options(), false);
    engine.device().device = nullptr;
    HBAOPlugin plugin;
    const plugin::StartupResult r = plugin.StartUp(engine, Options());
    EXPECT_EQ(r.status, plugin::StartupStatus::MissingEngineDevice);
    EXPECT_NE(r.detail.find("no D3D12 device"), std::string::npos) << r.detail;
    EXPECT_FALSE(plugin.Started());
    ASSERT_FALSE(engine.log.empty());
    EXPECT_NE(engine.log.back().find("HBAO+ does not start"), std::string::npos);
}

// Ranges lent for fewer calls than the start-up options keep apart: the first view is refused,
// naming the field, and logged; later views are refused without trying again, and nothing is
// recorded or left alive.
TEST(D3D12Plugin, ATooSmallLentRangeIsRefusedNamingIt) {
    D3D12TestDevice& d = ProcessD3D12TestDevice();
    ASSERT_TRUE(d.ok()) << d.error();
    D3D12TestEngine engine(d, Options(), false);
    engine.device().shaderVisibleCbvSrvUav.count = d3d12::CbvSrvUavDescriptorCount(1);
    View a(d, 32, 32);
    const unsigned long references = d.DeviceReferences();
    HBAOPlugin plugin;
    ASSERT_TRUE(plugin.StartUp(engine, Options()).Ok());
    plugin.BeginFrame();
    Result r = plugin.RenderView(a.Describe(d.List()));
    EXPECT_EQ(r.status, Status::D3D12InsufficientDescriptors);
    EXPECT_NE(std::string(r.detail).find("shaderVisibleCbvSrvUav"), std::string::npos) << r.detail;
    ASSERT_FALSE(engine.log.empty());
    EXPECT_NE(engine.log.back().find("D3D12InsufficientDescriptors"), std::string::npos)
        << engine.log.back();
    r = plugin.RenderView(a.Describe(d.List()));
    EXPECT_FALSE(r.Ok());
    EXPECT_NE(std::string(r.detail).find("context creation failed"), std::string::npos) << r.detail;
    EXPECT_EQ(plugin.D3D12Context(), nullptr);
    d.Submit();
    for (float v : a.Red(d))
        ASSERT_EQ(v, 0.5f) << "a refused view wrote the output";
    plugin.ShutDown();
    EXPECT_EQ(d.DeviceReferences(), references);
    ExpectNoValidationMessages(d);
}

}  // namespace
}  // namespace hbao::testing

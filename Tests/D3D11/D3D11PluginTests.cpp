// The plugin on D3D11, driven by a small test engine on the D3D11 test device under wine: start-up
// with the engine's device, two views a frame equal to the library's own output, a steady state
// that makes no D3D11 object, a console change that changes the picture, a resize, timings, a
// disabled stage that leaves the output alone, a view of another RHI refused, and shut-down with
// every D3D11 object of the plugin released; an engine without a device is refused at start-up.
#include <gtest/gtest.h>
#include <hbao_plugin/ConsoleCommands.h>
#include <hbao_plugin/HBAOPlugin.h>

#include <cmath>
#include <string>
#include <vector>

#include "D3D11TestDevice.h"
#include "ProceduralScene.h"

namespace hbao::testing {
namespace {

using plugin::HBAOPlugin;

D3D11TestDevice& Device() {
    static D3D11TestDevice device;
    return device;
}

class D3D11TestEngine : public plugin::EngineAdapter {
public:
    D3D11TestEngine(D3D11TestDevice& d, bool timestamps) {
        device_.device = d.Device();
        device_.enableTimestamps = timestamps;
    }
    plugin::Rhi GetRhi() const override { return plugin::Rhi::D3D11; }
    const plugin::D3D11Device* GetD3D11Device() const override { return &device_; }
    void RegisterPostProcessPass(plugin::InjectionPoint, const char* name) override {
        registered.push_back(name);
    }
    void Log(plugin::LogLevel, const char* message) override { log.push_back(message); }
    plugin::D3D11Device& device() { return device_; }
    std::vector<std::string> registered, log;

private:
    plugin::D3D11Device device_;
};

plugin::StartupOptions Options() {
    plugin::StartupOptions o;
    o.descriptorPath = HBAO_PLUGIN_DESCRIPTOR;
    o.configDirectory = HBAO_CONFIG_DIR;
    return o;
}

// One view's textures: the courtyard's depth (a typeless depth buffer) and an RGBA32F output
// cleared to grey.
struct View {
    D3D11TestTexture depth, out;
    uint32_t width = 0, height = 0;
    scenes::Camera camera;

    View(D3D11TestDevice& d, uint32_t w, uint32_t h)
        : width(w),
          height(h),
          camera(scenes::LookAt(scenes::Convention::D3D, {-2, 3, -6}, {0, 1, 4}, 60, double(w) / h,
                                0.1, 100)) {
        const auto scene = scenes::Render(scenes::Courtyard(), camera, {w, h, 1, 0.0f, 1.0f});
        depth = d.MakeDepth(w, h, scene.hardwareDepth.texels.data());
        out = d.MakeRenderTarget(DXGI_FORMAT_R32G32B32A32_FLOAT, w, h, 1, true);
        Clear(d);
    }
    void Clear(D3D11TestDevice& d) {
        const float grey[4] = {0.5f, 0.5f, 0.5f, 1.0f};
        d.Clear(out, grey);
    }
    plugin::D3D11View Describe(ID3D11DeviceContext* context) const {
        plugin::D3D11View v;
        v.deviceContext = context;
        v.input.depth.projection = scenes::ToProjection(camera);
        v.input.depthTexture = {depth.shaderResourceView.Get(), {width, height, 1}};
        v.output.target.renderTargetView = out.renderTargetView.Get();
        v.output.target.info = {width, height, 1};
        return v;
    }
    std::vector<float> Red(D3D11TestDevice& d) {
        const std::vector<float> rgba = d.Read(out.texture.Get(), 0);
        std::vector<float> red;
        for (size_t i = 0; i < rgba.size(); i += 4)
            red.push_back(rgba[i]);
        return red;
    }
};

int Occluded(const std::vector<float>& red) {
    int n = 0;
    for (float v : red)
        n += v < 0.9f;  // the AO overwrites the grey
    return n;
}

TEST(D3D11Plugin, StartTwoViewsConsoleChangeResizeDisableAndShutDown) {
    D3D11TestDevice& d = Device();
    ASSERT_TRUE(d.ok()) << d.error();
    plugin::StartupOptions options = Options();
    const char* argv[] = {"engine", "-cvar", "r.HBAO.Radius=2.5"};
    options.argc = 3;
    options.argv = argv;
    D3D11TestEngine engine(d, /*timestamps=*/true);
    View a(d, 96, 64), b(d, 64, 40), c(d, 80, 56);
    // Every D3D11 object holds a reference on the device: what is alive before start-up is what
    // must be alive after shut-down.
    const unsigned long referencesBefore = d.DeviceReferences();
    HBAOPlugin plugin;
    const plugin::StartupResult started = plugin.StartUp(engine, options);
    ASSERT_TRUE(started.Ok()) << started.detail;
    ASSERT_FALSE(engine.log.empty());
    EXPECT_NE(engine.log.back().find("started on D3D11"), std::string::npos) << engine.log.back();
    EXPECT_EQ(engine.registered, (std::vector<std::string>{"HBAO+"}));
    EXPECT_EQ(plugin.D3D11Context(), nullptr) << "the context is made on first use";

    const auto frame = [&](std::vector<View*> views) {
        plugin.BeginFrame();
        for (View* v : views) {
            const Result r = plugin.RenderView(v->Describe(d.Context()));
            ASSERT_TRUE(r.Ok()) << r.detail;
        }
    };
    frame({&a, &b});
    ASSERT_NE(plugin.D3D11Context(), nullptr);
    const std::vector<float> first = a.Red(d);
    EXPECT_GT(Occluded(first), 50) << "the view got AO";
    EXPECT_GT(Occluded(b.Red(d)), 20) << "the second view got AO";

    // The plugin renders what the library renders with the console's parameters.
    {
        d3d11::ContextCreateInfo info;
        info.device = d.Device();
        d3d11::Context* direct = nullptr;
        ASSERT_TRUE(d3d11::CreateContext(info, &direct).Ok());
        a.Clear(d);
        const plugin::D3D11View v = a.Describe(d.Context());
        const Parameters p = plugin.Console().Snapshot().parameters;
        ASSERT_TRUE(direct->RenderAO(d.Context(), v.input, p, v.output).Ok());
        EXPECT_EQ(a.Red(d), first) << "the plugin's view differs from the library's own output";
        direct->Release();
    }

    // Steady state: a repeated frame makes no D3D11 object and no target.
    const ContextStatistics afterTwoViews = plugin.D3D11Context()->GetStatistics();
    const unsigned long referencesRunning = d.DeviceReferences();
    frame({&a, &b});
    EXPECT_EQ(plugin.D3D11Context()->GetStatistics().imagesCreated, afterTwoViews.imagesCreated);
    EXPECT_EQ(d.DeviceReferences(), referencesRunning) << "a repeated frame made a D3D11 object";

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
    const ContextStatistics resized = plugin.D3D11Context()->GetStatistics();
    EXPECT_GT(resized.imagesCreated, afterTwoViews.imagesCreated);
    int written = 0;
    for (float v : c.Red(d))
        written += v != 0.5f;
    EXPECT_EQ(written, int(c.width * c.height)) << "the resized view got AO everywhere";
    frame({&c, &b});
    EXPECT_EQ(plugin.D3D11Context()->GetStatistics().imagesCreated, resized.imagesCreated);

    // The newest view's pass times, once the GPU ran it (read without waiting).
    PassTimings timings;
    for (int i = 0; i < 1000 && !timings.valid; ++i) {
        ASSERT_TRUE(plugin.GetTimings(&timings).Ok());
        if (!timings.valid) Sleep(1);
    }
    EXPECT_TRUE(timings.valid);
    EXPECT_GT(timings.totalMilliseconds, 0.0);

    // Disabled: the stage is skipped and the output keeps its clear colour.
    ASSERT_TRUE(plugin.Console().Set("r.HBAO.Enable", "0", plugin::SetBy::Console).ok);
    a.Clear(d);
    frame({&a});
    for (float v : a.Red(d))
        ASSERT_EQ(v, 0.5f) << "a disabled stage wrote the output";

    // A D3D12 view on a D3D11 engine is refused, naming what to call instead.
    const Result refused = plugin.RenderView(plugin::D3D12View{});
    EXPECT_EQ(refused.status, Status::InvalidEnumValue);
    EXPECT_NE(
        std::string(refused.detail).find("renders with D3D11: call RenderView with a D3D11View"),
        std::string::npos)
        << refused.detail;

    plugin.ShutDown();
    EXPECT_EQ(plugin.D3D11Context(), nullptr);
    EXPECT_FALSE(plugin.Started());
    EXPECT_EQ(d.DeviceReferences(), referencesBefore)
        << "objects of the plugin's context are still alive after shut-down";
}

TEST(D3D11Plugin, RefusesToStartWithoutAD3D11Device) {
    D3D11TestDevice& d = Device();
    ASSERT_TRUE(d.ok()) << d.error();
    D3D11TestEngine engine(d, false);
    engine.device().device = nullptr;
    HBAOPlugin plugin;
    const plugin::StartupResult r = plugin.StartUp(engine, Options());
    EXPECT_EQ(r.status, plugin::StartupStatus::MissingEngineDevice);
    EXPECT_NE(r.detail.find("no D3D11 device"), std::string::npos) << r.detail;
    EXPECT_FALSE(plugin.Started());
}

}  // namespace
}  // namespace hbao::testing

// The plugin's whole lifecycle, driven by a small test engine on lavapipe with the validation
// layer: start-up, frames with two views, a resize, a console change that changes the output,
// a disabled stage, shut-down with no Vulkan object left behind.
#include <gtest/gtest.h>
#include <hbao_plugin/ConsoleCommands.h>
#include <hbao_plugin/HBAOPlugin.h>

#include <memory>
#include <string>
#include <vector>

#include "ProceduralScene.h"
#include "VulkanTestDevice.h"

namespace hbao::testing {
namespace {

using plugin::EngineAdapter;
using plugin::HBAOPlugin;

class TestEngine : public EngineAdapter {
public:
    explicit TestEngine(VulkanTestDevice& d, plugin::Rhi rhi = plugin::Rhi::Vulkan,
                        bool timestamps = false)
        : rhi_(rhi) {
        device_.enableTimestamps = timestamps;
        device_.instance = d.instance();
        device_.physicalDevice = d.physicalDevice();
        device_.device = d.device();
        device_.queueFamilyIndex = d.queueFamily();
    }
    plugin::Rhi GetRhi() const override { return rhi_; }
    const plugin::VulkanDevice* GetVulkanDevice() const override { return &device_; }
    void RegisterPostProcessPass(plugin::InjectionPoint point, const char* name) override {
        registered.push_back(std::string(name) + "@" + std::to_string(static_cast<int>(point)));
    }
    void Log(plugin::LogLevel level, const char* message) override {
        log.push_back(std::to_string(static_cast<int>(level)) + " " + message);
    }
    std::vector<std::string> registered, log;

private:
    plugin::Rhi rhi_;
    plugin::VulkanDevice device_;
};

// One view's images: a depth buffer of the courtyard and an output cleared to grey.
struct View {
    TestImage depth, out;
    uint32_t width = 0, height = 0;
    plugin::VulkanView Describe(VkCommandBuffer cb) const {
        plugin::VulkanView v;
        v.commandBuffer = cb;
        const auto camera = scenes::LookAt(scenes::Convention::D3D, {-2, 3, -6}, {0, 1, 4}, 60,
                                           double(width) / height, 0.1, 100);
        v.input.depth.projection = scenes::ToProjection(camera);
        v.input.depthTexture = {depth.image,
                                depth.view,
                                VK_FORMAT_D32_SFLOAT,
                                VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,
                                {width, height, 1}};
        v.output.target = {out.image,
                           out.view,
                           VK_FORMAT_R32G32B32A32_SFLOAT,
                           VK_IMAGE_LAYOUT_GENERAL,
                           {width, height, 1}};
        return v;
    }
};

View MakeView(VulkanTestDevice& d, uint32_t w, uint32_t h) {
    View v;
    v.width = w;
    v.height = h;
    const auto camera = scenes::LookAt(scenes::Convention::D3D, {-2, 3, -6}, {0, 1, 4}, 60,
                                       double(w) / h, 0.1, 100);
    const auto scene = scenes::Render(scenes::Courtyard(), camera, {w, h, 1, 0.0f, 1.0f});
    v.depth = d.CreateImage(VK_FORMAT_D32_SFLOAT, w, h, VK_IMAGE_USAGE_SAMPLED_BIT);
    d.Upload(v.depth, scene.hardwareDepth.texels.data(), size_t{w} * h * 4,
             VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
    v.out = d.CreateImage(VK_FORMAT_R32G32B32A32_SFLOAT, w, h, VK_IMAGE_USAGE_STORAGE_BIT);
    const float grey[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    d.Clear(v.out, grey, VK_IMAGE_LAYOUT_GENERAL);
    return v;
}

std::vector<float> Red(VulkanTestDevice& d, const View& v) {
    const std::vector<float> rgba = d.Download(v.out.image, VK_FORMAT_R32G32B32A32_SFLOAT, v.width,
                                               v.height, 0, VK_IMAGE_LAYOUT_GENERAL);
    std::vector<float> red;
    for (size_t i = 0; i < rgba.size(); i += 4)
        red.push_back(rgba[i]);
    return red;
}

plugin::StartupOptions Options() {
    plugin::StartupOptions o;
    o.descriptorPath = HBAO_PLUGIN_DESCRIPTOR;
    o.configDirectory = HBAO_CONFIG_DIR;
    return o;
}

TEST(PluginLifecycle, StartFramesResizeConsoleChangeAndShutDown) {
    auto d = std::make_unique<VulkanTestDevice>();
    ASSERT_TRUE(d->ok()) << d->error();
    TestEngine engine(*d);
    HBAOPlugin plugin;
    plugin::StartupOptions options = Options();
    const char* argv[] = {"engine", "-cvar", "r.HBAO.Radius=2.5"};
    options.argc = 3;
    options.argv = argv;
    const plugin::StartupResult started = plugin.StartUp(engine, options);
    ASSERT_TRUE(started.Ok()) << started.detail;
    EXPECT_EQ(engine.registered, (std::vector<std::string>{"HBAO+@1"}));
    EXPECT_EQ(plugin.Console().WhoSet("r.HBAO.Radius"), plugin::SetBy::CommandLine);
    EXPECT_EQ(plugin.VulkanContext(), nullptr) << "the context is made on first use";

    View a = MakeView(*d, 96, 64), b = MakeView(*d, 64, 40);
    const auto frame = [&](std::vector<const View*> views) {
        plugin.BeginFrame();
        d->Submit([&](VkCommandBuffer cb) {
            for (const View* v : views)
                ASSERT_TRUE(plugin.RenderView(v->Describe(cb)).Ok());
        });
    };
    frame({&a, &b});  // two views in one frame
    ASSERT_NE(plugin.VulkanContext(), nullptr);
    const std::vector<float> first = Red(*d, a);
    int occluded = 0;
    for (float v : first)
        occluded += v < 0.9f;
    EXPECT_GT(occluded, 50) << "the view got AO";
    const ContextStatistics afterTwoViews = plugin.VulkanContext()->GetStatistics();

    frame({&a, &b});  // steady state: nothing new
    EXPECT_EQ(plugin.VulkanContext()->GetStatistics().imagesCreated, afterTwoViews.imagesCreated);

    // A console change from "another part of the engine" is picked up at the next frame.
    ASSERT_TRUE(
        plugin::ExecuteCommand(plugin.Console(), "r.HBAO.Radius 0.5", plugin::SetBy::Console).ok);
    const float grey[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    d->Clear(a.out, grey, VK_IMAGE_LAYOUT_GENERAL);
    frame({&a});
    const std::vector<float> smaller = Red(*d, a);
    double changed = 0.0;
    for (size_t i = 0; i < first.size(); ++i)
        changed += std::abs(first[i] - smaller[i]);
    EXPECT_GT(changed, 1.0) << "a smaller radius changes the picture";

    // A resize: the new size's targets are made once.
    View c = MakeView(*d, 80, 56);
    frame({&c, &b});
    const ContextStatistics resized = plugin.VulkanContext()->GetStatistics();
    EXPECT_GT(resized.imagesCreated, afterTwoViews.imagesCreated);
    frame({&c, &b});
    EXPECT_EQ(plugin.VulkanContext()->GetStatistics().imagesCreated, resized.imagesCreated);

    // Disabled: the stage is skipped and the output keeps its clear colour.
    ASSERT_TRUE(plugin.Console().Set("r.HBAO.Enable", "0", plugin::SetBy::Console).ok);
    d->Clear(a.out, grey, VK_IMAGE_LAYOUT_GENERAL);
    frame({&a});
    for (float v : Red(*d, a))
        ASSERT_EQ(v, 0.5f);

    plugin.ShutDown();
    EXPECT_EQ(plugin.VulkanContext(), nullptr);
    for (View* v : {&a, &b, &c}) {
        d->Destroy(v->depth);
        d->Destroy(v->out);
    }
    d->DestroyDevice();  // the validation layer reports any object the plugin left alive
    std::string messages;
    for (const std::string& m : d->validationMessages())
        messages += m + "\n";
    EXPECT_TRUE(d->validationMessages().empty()) << messages;
}

// A view may carry its own settings (a debug viewport beside the main one); the frame's
// snapshot is then not used for it. With timestamps on, the newest view's pass times come back.
TEST(PluginLifecycle, PerViewSettingsOverrideTheFrameAndTimingsComeBack) {
    auto d = std::make_unique<VulkanTestDevice>();
    ASSERT_TRUE(d->ok()) << d->error();
    TestEngine engine(*d, plugin::Rhi::Vulkan, /*timestamps=*/true);
    HBAOPlugin plugin;
    ASSERT_TRUE(plugin.StartUp(engine, Options()).Ok());
    PassTimings timings;
    ASSERT_TRUE(plugin.GetTimings(&timings).Ok());
    EXPECT_FALSE(timings.valid) << "no view rendered yet";

    // The console turns the stage off; a view with its own settings still renders.
    ASSERT_TRUE(plugin.Console().Set("r.HBAO.Enable", "0", plugin::SetBy::Console).ok);
    View a = MakeView(*d, 96, 64);
    plugin::ViewSettings own = plugin.Console().Snapshot();
    own.enable = true;
    own.parameters.radius = 2.5f;  // as the lifecycle test above: occlusion at this size
    plugin.BeginFrame();
    d->Submit([&](VkCommandBuffer cb) {
        plugin::VulkanView v = a.Describe(cb);
        v.settings = &own;
        ASSERT_TRUE(plugin.RenderView(v).Ok());
    });
    const std::vector<float> ao = Red(*d, a);
    int occluded = 0;
    for (float v : ao)
        occluded += v < 0.9f;
    EXPECT_GT(occluded, 50) << "the view's own settings enabled it";
    ASSERT_TRUE(plugin.GetTimings(&timings).Ok());
    ASSERT_TRUE(timings.valid);
    EXPECT_GE(timings.count, 3u);
    EXPECT_STREQ(timings.passes[0].pass, "LinearizeDepth");
    EXPECT_GT(timings.totalMilliseconds, 0.0);

    // The same view with a debug view of its own shows normals, not the AO.
    own.debugView = RenderMask::DebugNormals;
    plugin.BeginFrame();
    d->Submit([&](VkCommandBuffer cb) {
        plugin::VulkanView v = a.Describe(cb);
        v.settings = &own;
        ASSERT_TRUE(plugin.RenderView(v).Ok());
    });
    const std::vector<float> normals = Red(*d, a);
    double changed = 0.0;
    for (size_t i = 0; i < ao.size(); ++i)
        changed += std::abs(ao[i] - normals[i]);
    EXPECT_GT(changed, 10.0);

    // Without its own settings the view follows the console again: skipped, output untouched.
    const float grey[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    d->Clear(a.out, grey, VK_IMAGE_LAYOUT_GENERAL);
    plugin.BeginFrame();
    d->Submit([&](VkCommandBuffer cb) { ASSERT_TRUE(plugin.RenderView(a.Describe(cb)).Ok()); });
    for (float v : Red(*d, a))
        ASSERT_EQ(v, 0.5f);

    plugin.ShutDown();
    d->Destroy(a.depth);
    d->Destroy(a.out);
    d->DestroyDevice();
    EXPECT_TRUE(d->validationMessages().empty());
}

// A refusal at render time names the field of Parameters; the log adds the console variable
// that holds it, which is what a user of the plugin set.
TEST(PluginLifecycle, ARefusedFieldIsLoggedWithItsConsoleVariable) {
    auto d = std::make_unique<VulkanTestDevice>();
    ASSERT_TRUE(d->ok()) << d->error();
    TestEngine engine(*d, plugin::Rhi::Vulkan, /*timestamps=*/false);
    HBAOPlugin plugin;
    ASSERT_TRUE(plugin.StartUp(engine, Options()).Ok());
    View a = MakeView(*d, 32, 32);
    plugin::ViewSettings own = plugin.Console().Snapshot();
    own.parameters.depthThreshold.enable = true;  // maxViewDepth still 0
    plugin.BeginFrame();
    d->Submit([&](VkCommandBuffer cb) {
        plugin::VulkanView v = a.Describe(cb);
        v.settings = &own;
        EXPECT_EQ(plugin.RenderView(v).status, Status::ParameterOutOfRange);
    });
    ASSERT_FALSE(engine.log.empty());
    EXPECT_NE(engine.log.back().find("parameters.depthThreshold.maxViewDepth = 0 is outside"),
              std::string::npos)
        << engine.log.back();
    EXPECT_NE(engine.log.back().find("(console variable r.HBAO.DepthThreshold.MaxViewDepth)"),
              std::string::npos)
        << engine.log.back();
    plugin.ShutDown();
    d->Destroy(a.depth);
    d->Destroy(a.out);
    d->DestroyDevice();
    EXPECT_TRUE(d->validationMessages().empty());
}

// A radius that reaches no pixel of the scene gives AO 1 everywhere: the plugin says so once,
// naming the console variable and the engine's metres-to-view-units factor, says when the AO
// reaches the pixels again, and warns again only when it stops reaching them once more. Each
// view reports the newest finished call (the frame before).
TEST(PluginLifecycle, WarnsOnceWhenTheRadiusReachesNoPixelAndAgainOnlyAfterItDid) {
    auto d = std::make_unique<VulkanTestDevice>();
    ASSERT_TRUE(d->ok()) << d->error();
    TestEngine engine(*d);
    HBAOPlugin plugin;
    plugin::StartupOptions options = Options();
    const char* argv[] = {"engine", "-cvar", "r.HBAO.Radius=0.02"};
    options.argc = 3;
    options.argv = argv;
    ASSERT_TRUE(plugin.StartUp(engine, options).Ok());
    View a = MakeView(*d, 96, 64);
    const auto frames = [&](int count) {
        for (int i = 0; i < count; ++i) {
            plugin.BeginFrame();
            d->Submit(
                [&](VkCommandBuffer cb) { ASSERT_TRUE(plugin.RenderView(a.Describe(cb)).Ok()); });
        }
    };
    const auto count = [&](const char* text) {
        int n = 0;
        for (const std::string& line : engine.log)
            n += line.find(text) != std::string::npos;
        return n;
    };
    const std::string warning = std::to_string(static_cast<int>(plugin::LogLevel::Warning)) +
                                " HBAO+: 100 % of the covered pixels are out of reach";
    frames(3);
    EXPECT_EQ(count(warning.c_str()), 1);
    EXPECT_EQ(count("r.HBAO.Radius 0.02 (metres) times the engine's "
                    "input.depth.metersToViewSpaceUnits 1 is"),
              1);
    CoverageReport coverage;
    ASSERT_TRUE(plugin.GetCoverage(&coverage).Ok());
    ASSERT_TRUE(coverage.valid);
    EXPECT_EQ(coverage.pixels, 96u * 4u) << "every 16th row";
    EXPECT_GT(coverage.coveredPixels, 0u);
    EXPECT_EQ(coverage.outOfReachPixels, coverage.coveredPixels);

    ASSERT_TRUE(plugin.Console().Set("r.HBAO.Radius", "2.5", plugin::SetBy::Console).ok);
    frames(3);
    EXPECT_EQ(count("HBAO+: the AO reaches most covered pixels again"), 1);
    EXPECT_EQ(count(warning.c_str()), 1);
    ASSERT_TRUE(plugin.GetCoverage(&coverage).Ok());
    EXPECT_LT(coverage.OutOfReachShare(), 0.5);

    ASSERT_TRUE(plugin.Console().Set("r.HBAO.Radius", "0.02", plugin::SetBy::Console).ok);
    frames(3);
    EXPECT_EQ(count(warning.c_str()), 2);

    plugin.ShutDown();
    d->Destroy(a.depth);
    d->Destroy(a.out);
    d->DestroyDevice();
    EXPECT_TRUE(d->validationMessages().empty());
}

// Which RHI and platform start is Tests/Unit/PluginStartupTests.cpp's.
TEST(PluginLifecycle, RefusesToStartWithABadDescriptor) {
    VulkanTestDevice d;
    ASSERT_TRUE(d.ok()) << d.error();
    TestEngine engine(d);
    HBAOPlugin plugin;
    plugin::StartupOptions options = Options();
    options.descriptorPath = "/nonexistent/plugin.json";
    plugin::StartupResult r = plugin.StartUp(engine, options);
    EXPECT_EQ(r.status, plugin::StartupStatus::InvalidPluginDescriptor);
    EXPECT_FALSE(plugin.Started());
    ASSERT_FALSE(engine.log.empty());
    EXPECT_NE(engine.log.back().find("HBAO+ does not start: /nonexistent/plugin.json"),
              std::string::npos)
        << engine.log.back();

    EXPECT_FALSE(plugin.RenderView(plugin::VulkanView{}).Ok()) << "not started";
}

}  // namespace
}  // namespace hbao::testing

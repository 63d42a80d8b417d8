// The plugin on OpenGL, driven by a small test engine on llvmpipe through EGL with KHR_debug on:
// start-up with the engine's get-proc-address, a view rendered through the plugin equal to the
// library's own output, a console change that changes it, a disabled stage that leaves the output
// alone, a view of the other RHI refused with the reason, timings, and shut-down.
#include <gtest/gtest.h>
#include <hbao_plugin/ConsoleCommands.h>
#include <hbao_plugin/HBAOPlugin.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "GLTestDevice.h"
#include "ProceduralScene.h"

namespace hbao::testing {
namespace {

using plugin::HBAOPlugin;

GLTestDevice& Device() {
    static GLTestDevice device;
    return device;
}

class GLTestEngine : public plugin::EngineAdapter {
public:
    explicit GLTestEngine(bool timestamps = false) {
        device_.getProcAddress = &GLTestDevice::GetProcAddress;
        device_.enableTimestamps = timestamps;
    }
    plugin::Rhi GetRhi() const override { return plugin::Rhi::OpenGL; }
    const plugin::GLDevice* GetGLDevice() const override { return given_ ? &device_ : nullptr; }
    void RegisterPostProcessPass(plugin::InjectionPoint, const char* name) override {
        registered.push_back(name);
    }
    void Log(plugin::LogLevel, const char* message) override { log.push_back(message); }
    void GiveNoDevice() { given_ = false; }
    std::vector<std::string> registered, log;

private:
    plugin::GLDevice device_;
    bool given_ = true;
};

plugin::StartupOptions Options() {
    plugin::StartupOptions o;
    o.descriptorPath = HBAO_PLUGIN_DESCRIPTOR;
    o.configDirectory = HBAO_CONFIG_DIR;
    return o;
}

// A depth texture of the courtyard and an output framebuffer cleared to grey.
struct GLViewImages {
    static constexpr uint32_t kWidth = 96, kHeight = 64;
    GLuint depth = 0, out = 0, framebuffer = 0;
    scenes::Camera camera = scenes::LookAt(scenes::Convention::GL, {-2, 3, -6}, {0, 1, 4}, 60,
                                           double(kWidth) / kHeight, 0.1, 100);
    GLViewImages() {
        GLTestDevice& d = Device();
        const auto scene =
            scenes::Render(scenes::Courtyard(), camera, {kWidth, kHeight, 1, 0.0f, 1.0f});
        depth = d.CreateTexture2D(GL_DEPTH_COMPONENT32F, kWidth, kHeight,
                                  scene.hardwareDepth.texels.data(), 1);
        out = d.CreateTexture2D(GL_RGBA16F, kWidth, kHeight);
        framebuffer = d.CreateFramebuffer(out);
        Clear();
    }
    ~GLViewImages() {
        Device().DeleteFramebuffer(framebuffer);
        Device().DeleteTexture(depth);
        Device().DeleteTexture(out);
    }
    void Clear() {
        const GLFunctions& gl = Device().gl();
        gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
        gl.ClearColor(0.5f, 0.5f, 0.5f, 1.0f);
        gl.Clear(GL_COLOR_BUFFER_BIT);
        gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    }
    plugin::GLView Describe() const {
        plugin::GLView v;
        v.input.depth.projection = scenes::ToProjection(camera);
        v.input.depthTexture = {GL_TEXTURE_2D, depth, {kWidth, kHeight, 1}};
        v.output.target.framebuffer = framebuffer;
        v.output.target.info = {kWidth, kHeight, 1};
        return v;
    }
    std::vector<float> Read() const { return Device().Download(out, GL_RGBA, kWidth, kHeight); }
};

double MeanRed(const std::vector<float>& rgba) {
    double sum = 0.0;
    for (size_t i = 0; i < rgba.size(); i += 4)
        sum += rgba[i];
    return sum / double(rgba.size() / 4);
}

TEST(GLPlugin, StartRenderConsoleChangeDisableAndShutDown) {
    ASSERT_TRUE(Device().ok()) << Device().error();
    Device().ClearMessages();
    GLTestEngine engine(true);
    HBAOPlugin plugin;
    plugin::StartupOptions options = Options();
    const char* argv[] = {"engine", "-cvar", "r.HBAO.Radius=2"};
    options.argc = 3;
    options.argv = argv;
    const plugin::StartupResult started = plugin.StartUp(engine, options);
    ASSERT_TRUE(started.Ok()) << started.detail;
    ASSERT_FALSE(engine.log.empty());
    EXPECT_NE(engine.log.back().find("started on OpenGL"), std::string::npos) << engine.log.back();
    GLViewImages view;

    plugin.BeginFrame();
    Result r = plugin.RenderView(view.Describe());
    ASSERT_TRUE(r.Ok()) << r.detail;
    ASSERT_NE(plugin.GLContext(), nullptr);
    const std::vector<float> first = view.Read();
    const double firstMean = MeanRed(first);
    double darkest = 1.0;
    for (size_t i = 0; i < first.size(); i += 4)
        darkest = std::min(darkest, double(first[i]));
    EXPECT_LT(darkest, 0.9) << "the courtyard has occlusion";
    EXPECT_GT(firstMean, 0.3);
    for (size_t i = 3; i < first.size(); i += 4)
        ASSERT_EQ(first[i], 1.0f) << "OverwriteRGB keeps the output's alpha";

    // The plugin renders what the library renders with the same parameters.
    {
        gl::ContextCreateInfo info;
        info.getProcAddress = &GLTestDevice::GetProcAddress;
        gl::Context* direct = nullptr;
        ASSERT_TRUE(gl::CreateContext(info, &direct).Ok());
        view.Clear();
        plugin::GLView v = view.Describe();
        const Parameters p = plugin.Console().Snapshot().parameters;
        ASSERT_TRUE(direct->RenderAO(v.input, p, v.output).Ok());
        const std::vector<float> library = view.Read();
        direct->Release();
        double worst = 0.0;
        for (size_t i = 0; i < library.size(); ++i)
            worst = std::max(worst, double(std::abs(library[i] - first[i])));
        EXPECT_EQ(worst, 0.0) << "the plugin's view differs from the library's own output";
    }

    // A larger radius darkens the courtyard.
    ASSERT_TRUE(
        plugin::ExecuteCommand(plugin.Console(), "r.HBAO.Radius 4", plugin::SetBy::Console).ok);
    plugin.BeginFrame();
    view.Clear();
    ASSERT_TRUE(plugin.RenderView(view.Describe()).Ok());
    const double widerMean = MeanRed(view.Read());
    std::printf("    mean AO: radius 2 %.4f, radius 4 %.4f\n", firstMean, widerMean);
    EXPECT_LT(widerMean, firstMean - 0.01);

    // Disabled: the output stays as the engine left it.
    ASSERT_TRUE(plugin.Console().Set("r.HBAO.Enable", "0", plugin::SetBy::Console).ok);
    plugin.BeginFrame();
    view.Clear();
    ASSERT_TRUE(plugin.RenderView(view.Describe()).Ok());
    const std::vector<float> untouched = view.Read();
    for (size_t i = 0; i < untouched.size(); ++i)
        ASSERT_EQ(untouched[i], (i % 4 == 3) ? 1.0f : 0.5f) << "a disabled stage wrote at " << i;

    // A Vulkan view on an OpenGL engine is refused, naming both.
    r = plugin.RenderView(plugin::VulkanView{});
    EXPECT_EQ(r.status, Status::InvalidEnumValue);
    EXPECT_NE(std::string(r.detail).find("renders with OpenGL"), std::string::npos) << r.detail;

    Device().Finish();
    PassTimings t;
    ASSERT_TRUE(plugin.GetTimings(&t).Ok());
    EXPECT_TRUE(t.valid);
    EXPECT_GT(t.totalMilliseconds, 0.0);

    plugin.ShutDown();
    EXPECT_EQ(plugin.GLContext(), nullptr);
    EXPECT_FALSE(plugin.Started());
    std::string messages;
    for (const std::string& m : Device().messages())
        messages += m + "\n";
    EXPECT_TRUE(Device().messages().empty()) << messages;
}

TEST(GLPlugin, RefusesToStartWithoutAGLDevice) {
    ASSERT_TRUE(Device().ok()) << Device().error();
    GLTestEngine engine;
    engine.GiveNoDevice();
    HBAOPlugin plugin;
    const plugin::StartupResult r = plugin.StartUp(engine, Options());
    EXPECT_EQ(r.status, plugin::StartupStatus::MissingEngineDevice);
    EXPECT_NE(r.detail.find("no GL device"), std::string::npos) << r.detail;
    EXPECT_FALSE(plugin.Started());
    ASSERT_FALSE(engine.log.empty());
    EXPECT_NE(engine.log.back().find("HBAO+ does not start"), std::string::npos);
}

}  // namespace
}  // namespace hbao::testing

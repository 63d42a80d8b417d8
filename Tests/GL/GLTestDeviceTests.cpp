// The headless GL device the GL backend's tests stand on: its context, its debug output and its
// helpers, on llvmpipe here (or whatever GPU Mesa finds).
#include "GLTestDevice.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <type_traits>
#include <vector>

namespace hbao::testing {
namespace {

// What hbao::gl::ContextCreateInfo::getProcAddress takes.
static_assert(
    std::is_same_v<decltype(&GLTestDevice::GetProcAddress), void* (*)(const char*, void*)>);

std::string Joined(const std::vector<std::string>& messages) {
    std::string all;
    for (const std::string& m : messages)
        all += m + "\n";
    return all;
}

bool Contains(const std::vector<std::string>& messages, const std::string& text) {
    for (const std::string& m : messages)
        if (m.find(text) != std::string::npos) return true;
    return false;
}

GLint Integer(const GLTestDevice& device, GLenum name) {
    GLint value = -1;
    device.gl().GetIntegerv(name, &value);
    return value;
}

// Compiles and links one compute shader; 0 (with a test failure naming the log) when it fails.
GLuint ComputeProgram(const GLTestDevice& device, const char* source) {
    const GLFunctions& gl = device.gl();
    GLuint shader = gl.CreateShader(GL_COMPUTE_SHADER);
    gl.ShaderSource(shader, 1, &source, nullptr);
    gl.CompileShader(shader);
    GLint compiled = GL_FALSE;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
    char log[4096] = {};
    if (!compiled) {
        gl.GetShaderInfoLog(shader, sizeof(log), nullptr, log);
        ADD_FAILURE() << "compute shader did not compile:\n" << log;
        gl.DeleteShader(shader);
        return 0;
    }
    GLuint program = gl.CreateProgram();
    gl.AttachShader(program, shader);
    gl.LinkProgram(program);
    gl.DeleteShader(shader);
    GLint linked = GL_FALSE;
    gl.GetProgramiv(program, GL_LINK_STATUS, &linked);
    if (!linked) {
        gl.GetProgramInfoLog(program, sizeof(log), nullptr, log);
        ADD_FAILURE() << "compute program did not link:\n" << log;
        gl.DeleteProgram(program);
        return 0;
    }
    return program;
}

// Clears a framebuffer on an RGBA32F texture and reads the colour back; what every context the
// backend runs on must do without a debug message.
void ExpectClearReadsBack(GLTestDevice& device) {
    const GLFunctions& gl = device.gl();
    const uint32_t width = 5, height = 3;
    GLuint texture = device.CreateTexture2D(GL_RGBA32F, width, height);
    ASSERT_NE(texture, 0u) << Joined(device.messages());
    GLuint framebuffer = device.CreateFramebuffer(texture);
    ASSERT_NE(framebuffer, 0u) << Joined(device.messages());
    gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    gl.Viewport(0, 0, width, height);
    gl.ClearColor(0.25f, -0.5f, 0.75f, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    const std::vector<float> texels = device.Download(texture, GL_RGBA, width, height);
    ASSERT_EQ(texels.size(), size_t{width} * height * 4) << Joined(device.messages());
    for (size_t i = 0; i < texels.size(); i += 4) {
        EXPECT_EQ(texels[i + 0], 0.25f) << "texel " << i / 4;
        EXPECT_EQ(texels[i + 1], -0.5f) << "texel " << i / 4;
        EXPECT_EQ(texels[i + 2], 0.75f) << "texel " << i / 4;
        EXPECT_EQ(texels[i + 3], 1.0f) << "texel " << i / 4;
    }
    device.DeleteFramebuffer(framebuffer);
    device.DeleteTexture(texture);
    device.Finish();
    EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// One device per test (one at a time per process: they share the EGL display); every test ends
// with no debug message and no GL error recorded.
class GLTestDeviceTest : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(device.ok()) << device.error(); }
    void TearDown() override {
        EXPECT_TRUE(device.messages().empty()) << Joined(device.messages());
    }
    GLTestDevice device;
};

TEST_F(GLTestDeviceTest, CreatesACoreDebugContextOfAtLeast43) {
    std::printf("GL %d.%d, renderer %s\n", device.majorVersion(), device.minorVersion(),
                device.renderer().c_str());
    RecordProperty("renderer", device.renderer());
    EXPECT_FALSE(device.renderer().empty());
    EXPECT_GE(device.majorVersion() * 10 + device.minorVersion(), 43);
    EXPECT_EQ(Integer(device, GL_MAJOR_VERSION), device.majorVersion());
    EXPECT_EQ(Integer(device, GL_MINOR_VERSION), device.minorVersion());
    EXPECT_TRUE(Integer(device, GL_CONTEXT_PROFILE_MASK) & GL_CONTEXT_CORE_PROFILE_BIT);
    EXPECT_TRUE(Integer(device, GL_CONTEXT_FLAGS) & GL_CONTEXT_FLAG_DEBUG_BIT);
    EXPECT_TRUE(device.gl().IsEnabled(GL_DEBUG_OUTPUT));
    EXPECT_TRUE(device.gl().IsEnabled(GL_DEBUG_OUTPUT_SYNCHRONOUS));
    // The library's loader gets the same entry points as the device's own table.
    EXPECT_EQ(GLTestDevice::GetProcAddress("glGetIntegerv", nullptr),
              reinterpret_cast<void*>(device.gl().GetIntegerv));
    auto getIntegerv = reinterpret_cast<PFNGLGETINTEGERVPROC>(
        GLTestDevice::GetProcAddress("glGetIntegerv", nullptr));
    ASSERT_NE(getIntegerv, nullptr);
    GLint major = 0;
    getIntegerv(GL_MAJOR_VERSION, &major);
    EXPECT_EQ(major, device.majorVersion());
}

TEST_F(GLTestDeviceTest, ComputeShaderWritesAnR32fImageThatDownloadReadsBack) {
    const GLFunctions& gl = device.gl();
    // Not a multiple of the workgroup size: the shader's bounds check and the edges are tested.
    const uint32_t width = 37, height = 29;
    const std::vector<float> before(size_t{width} * height, -1.0f);
    GLuint texture = device.CreateTexture2D(GL_R32F, width, height, before.data(), 1);
    ASSERT_NE(texture, 0u) << Joined(device.messages());
    const char* source = R"(#version 430
layout(local_size_x = 8, local_size_y = 8) in;
layout(r32f, binding = 0) writeonly uniform image2D target;
void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(target)))) return;
    imageStore(target, p, vec4(float(p.y * 1000 + p.x) + 0.25));
}
)";
    GLuint program = ComputeProgram(device, source);
    ASSERT_NE(program, 0u);
    gl.UseProgram(program);
    gl.BindImageTexture(0, texture, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
    gl.DispatchCompute((width + 7) / 8, (height + 7) / 8, 1);
    gl.MemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
    gl.BindImageTexture(0, 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
    gl.UseProgram(0);
    gl.DeleteProgram(program);

    const std::vector<float> texels = device.Download(texture, GL_RED, width, height);
    ASSERT_EQ(texels.size(), before.size()) << Joined(device.messages());
    int wrong = 0;
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            const float expected = static_cast<float>(y * 1000 + x) + 0.25f;
            const float got = texels[y * width + x];
            if (got != expected && ++wrong <= 5) {
                ADD_FAILURE() << "(" << x << ", " << y << "): " << got << ", not " << expected;
            }
        }
    }
    EXPECT_EQ(wrong, 0);
    device.DeleteTexture(texture);
    EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(GLTestDeviceTest, DebugCallbackCatchesAProvokedErrorAndClearMessagesEmptiesIt) {
    const GLFunctions& gl = device.gl();
    gl.BindTexture(0x1234 /* no texture target */, 0);
    // Synchronous output: the message is there as soon as the call returns.
    ASSERT_FALSE(device.messages().empty());
    EXPECT_TRUE(Contains(device.messages(), "type ERROR")) << Joined(device.messages());
    EXPECT_TRUE(Contains(device.messages(), "source API")) << Joined(device.messages());
    EXPECT_EQ(gl.GetError(), static_cast<GLenum>(GL_INVALID_ENUM));
    device.ClearMessages();
    EXPECT_TRUE(device.messages().empty());

    // A clean sequence records nothing.
    ExpectClearReadsBack(device);
    EXPECT_TRUE(device.messages().empty()) << Joined(device.messages());
}

TEST_F(GLTestDeviceTest, RecordsErrorsAndWarningsOnly) {
    const GLFunctions& gl = device.gl();
    auto insert = [&](GLenum type, GLenum severity, GLuint id) {
        gl.DebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, type, id, severity, -1, "inserted");
    };
    insert(GL_DEBUG_TYPE_OTHER, GL_DEBUG_SEVERITY_NOTIFICATION, 1);
    insert(GL_DEBUG_TYPE_OTHER, GL_DEBUG_SEVERITY_LOW, 2);
    insert(GL_DEBUG_TYPE_PERFORMANCE, GL_DEBUG_SEVERITY_LOW, 3);
    insert(GL_DEBUG_TYPE_MARKER, GL_DEBUG_SEVERITY_NOTIFICATION, 4);
    EXPECT_TRUE(device.messages().empty()) << Joined(device.messages());

    insert(GL_DEBUG_TYPE_OTHER, GL_DEBUG_SEVERITY_HIGH, 11);
    insert(GL_DEBUG_TYPE_PERFORMANCE, GL_DEBUG_SEVERITY_MEDIUM, 12);
    insert(GL_DEBUG_TYPE_ERROR, GL_DEBUG_SEVERITY_LOW, 13);
    insert(GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR, GL_DEBUG_SEVERITY_LOW, 14);
    insert(GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR, GL_DEBUG_SEVERITY_NOTIFICATION, 15);
    ASSERT_EQ(device.messages().size(), 5u) << Joined(device.messages());
    EXPECT_EQ(device.messages()[0],
              "GL debug message: source APPLICATION, type OTHER, id 11, severity HIGH: inserted");
    EXPECT_EQ(device.messages()[1],
              "GL debug message: source APPLICATION, type PERFORMANCE, id 12, severity MEDIUM: "
              "inserted");
    EXPECT_TRUE(Contains(device.messages(), "type ERROR, id 13, severity LOW"));
    EXPECT_TRUE(Contains(device.messages(), "type DEPRECATED_BEHAVIOR, id 14"));
    EXPECT_TRUE(Contains(device.messages(), "type UNDEFINED_BEHAVIOR, id 15"));
    device.ClearMessages();
}

TEST_F(GLTestDeviceTest, HelpersRecordTheGLErrorsTheyRaise) {
    EXPECT_EQ(device.CreateTexture2D(0x1234 /* no internal format */, 4, 4), 0u);
    EXPECT_TRUE(Contains(device.messages(), "GL error 0x0500 after glTexStorage2D"))
        << Joined(device.messages());
    device.ClearMessages();

    // A framebuffer on a depth texture has no colour attachment that can be complete.
    GLuint depth = device.CreateTexture2D(GL_DEPTH_COMPONENT32F, 4, 4);
    ASSERT_NE(depth, 0u) << Joined(device.messages());
    EXPECT_EQ(device.CreateFramebuffer(depth), 0u);
    EXPECT_TRUE(Contains(device.messages(), "glCheckFramebufferStatus returned 0x8CD6"))
        << Joined(device.messages());
    device.ClearMessages();

    // The wrong size is refused before glGetTexImage could write past the buffer.
    EXPECT_TRUE(device.Download(depth, GL_DEPTH_COMPONENT, 8, 8).empty());
    EXPECT_TRUE(Contains(device.messages(), "is 4x4, not 8x8")) << Joined(device.messages());
    device.ClearMessages();
    device.DeleteTexture(depth);
}

TEST_F(GLTestDeviceTest, Rgba32fAndR32fRoundTripsAreExactAndRestoreTheState) {
    const GLFunctions& gl = device.gl();
    // Odd widths with pack and unpack alignment 8: rows of R32F would be padded if the helpers
    // kept the caller's pixel store state; they set their own and restore the caller's.
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 8);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 8);
    GLuint bound = 0;
    gl.GenTextures(1, &bound);
    gl.BindTexture(GL_TEXTURE_2D, bound);

    const uint32_t width = 13, height = 7;
    std::vector<float> rgba(size_t{width} * height * 4);
    for (size_t i = 0; i < rgba.size(); ++i)
        rgba[i] = (static_cast<float>(i) - 150.0f) * 0.37f;
    rgba[0] = 3.0e38f;
    rgba[1] = -1.17549435e-38f;
    rgba[2] = 0.1f;
    rgba[3] = 0.0f;
    GLuint texture = device.CreateTexture2D(GL_RGBA32F, width, height, rgba.data(), 4);
    ASSERT_NE(texture, 0u) << Joined(device.messages());
    EXPECT_EQ(device.Download(texture, GL_RGBA, width, height), rgba);
    device.DeleteTexture(texture);

    std::vector<float> red(size_t{width} * height);
    for (size_t i = 0; i < red.size(); ++i)
        red[i] = 1.0f / static_cast<float>(i + 3);
    texture = device.CreateTexture2D(GL_R32F, width, height, red.data(), 1);
    ASSERT_NE(texture, 0u) << Joined(device.messages());
    EXPECT_EQ(device.Download(texture, GL_RED, width, height), red);
    device.DeleteTexture(texture);

    EXPECT_EQ(Integer(device, GL_TEXTURE_BINDING_2D), static_cast<GLint>(bound));
    EXPECT_EQ(Integer(device, GL_UNPACK_ALIGNMENT), 8);
    EXPECT_EQ(Integer(device, GL_PACK_ALIGNMENT), 8);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    gl.DeleteTextures(1, &bound);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
}

TEST_F(GLTestDeviceTest, Depth32fRoundTripIsExact) {
    const uint32_t width = 11, height = 5;
    std::vector<float> depth(size_t{width} * height);
    for (size_t i = 0; i < depth.size(); ++i)
        depth[i] = static_cast<float>(i) / static_cast<float>(depth.size() - 1);
    depth[1] = 0.123456789f;
    depth[2] = 0.99999994f;  // the largest float below 1
    depth[3] = 1.0e-30f;
    GLuint texture = device.CreateTexture2D(GL_DEPTH_COMPONENT32F, width, height, depth.data());
    ASSERT_NE(texture, 0u) << Joined(device.messages());
    EXPECT_EQ(device.Download(texture, GL_DEPTH_COMPONENT, width, height), depth);
    device.DeleteTexture(texture);
}

TEST_F(GLTestDeviceTest, MultisampleTextureClearsAndResolves) {
    const GLFunctions& gl = device.gl();
    const uint32_t width = 6, height = 4, samples = 4;
    GLuint multisample = device.CreateTexture2DMultisample(GL_RGBA32F, width, height, samples);
    ASSERT_NE(multisample, 0u) << Joined(device.messages());
    gl.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, multisample);
    GLint actualSamples = 0, fixed = 0;
    gl.GetTexLevelParameteriv(GL_TEXTURE_2D_MULTISAMPLE, 0, GL_TEXTURE_SAMPLES, &actualSamples);
    gl.GetTexLevelParameteriv(GL_TEXTURE_2D_MULTISAMPLE, 0, GL_TEXTURE_FIXED_SAMPLE_LOCATIONS,
                              &fixed);
    gl.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    EXPECT_EQ(actualSamples, static_cast<GLint>(samples));
    EXPECT_EQ(fixed, GL_TRUE);

    GLuint resolved = device.CreateTexture2D(GL_RGBA32F, width, height);
    GLuint source = device.CreateFramebuffer(multisample);
    GLuint target = device.CreateFramebuffer(resolved);
    ASSERT_NE(source, 0u) << Joined(device.messages());
    ASSERT_NE(target, 0u) << Joined(device.messages());
    gl.BindFramebuffer(GL_FRAMEBUFFER, source);
    gl.Viewport(0, 0, width, height);
    gl.ClearColor(0.5f, 0.25f, -2.0f, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
    gl.BlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    const std::vector<float> texels = device.Download(resolved, GL_RGBA, width, height);
    ASSERT_EQ(texels.size(), size_t{width} * height * 4) << Joined(device.messages());
    for (size_t i = 0; i < texels.size(); i += 4) {
        EXPECT_EQ(texels[i + 0], 0.5f);
        EXPECT_EQ(texels[i + 1], 0.25f);
        EXPECT_EQ(texels[i + 2], -2.0f);
        EXPECT_EQ(texels[i + 3], 1.0f);
    }
    device.DeleteFramebuffer(source);
    device.DeleteFramebuffer(target);
    device.DeleteTexture(resolved);
    device.DeleteTexture(multisample);
}

// The library supports GL 3.2 core and later; a device asked for 3.2 gets at least that (llvmpipe
// gives its 4.5 core context), and the context is current, core, debug and usable.
TEST(GLTestDeviceVersion, AskedFor32ComesUpCoreAndUsable) {
    GLTestDevice device(3, 2);
    ASSERT_TRUE(device.ok()) << device.error();
    std::printf("asked for GL 3.2, got %d.%d (%s)\n", device.majorVersion(), device.minorVersion(),
                device.renderer().c_str());
    EXPECT_GE(device.majorVersion() * 10 + device.minorVersion(), 32);
    EXPECT_TRUE(Integer(device, GL_CONTEXT_PROFILE_MASK) & GL_CONTEXT_CORE_PROFILE_BIT);
    EXPECT_TRUE(Integer(device, GL_CONTEXT_FLAGS) & GL_CONTEXT_FLAG_DEBUG_BIT);
    ExpectClearReadsBack(device);
    EXPECT_TRUE(device.messages().empty()) << Joined(device.messages());
}

TEST(GLTestDeviceVersion, AnImpossibleVersionFailsWithAClearError) {
    GLTestDevice device(99, 0);
    ASSERT_FALSE(device.ok());
    EXPECT_NE(device.error().find("eglCreateContext(OpenGL 99.0 core, debug) failed: EGL error 0x"),
              std::string::npos)
        << device.error();
    // The helpers of a device that did not come up do nothing.
    EXPECT_EQ(device.CreateTexture2D(GL_R32F, 4, 4), 0u);
    EXPECT_TRUE(device.Download(1, GL_RED, 4, 4).empty());
    EXPECT_TRUE(device.messages().empty());
    // A device made after the failed one comes up.
    GLTestDevice next;
    EXPECT_TRUE(next.ok()) << next.error();
}

// The EGL device platform, which NVIDIA's driver offers instead of Mesa's surfaceless one, gives a
// working context too (Mesa offers both: HBAO_GL_TEST_EGL_PLATFORM=device picks it here).
TEST(GLTestDevicePlatform, TheDevicePlatformGivesAWorkingContext) {
    const char* before = std::getenv("HBAO_GL_TEST_EGL_PLATFORM");
    const std::string saved = before != nullptr ? before : "";
    ::setenv("HBAO_GL_TEST_EGL_PLATFORM", "device", 1);
    {
        GLTestDevice device;
        ASSERT_TRUE(device.ok()) << device.error();
        EXPECT_GE(device.majorVersion() * 10 + device.minorVersion(), 45);
        std::vector<float> values(16);
        for (size_t i = 0; i < values.size(); ++i)
            values[i] = 0.25f * static_cast<float>(i);
        const GLuint texture = device.CreateTexture2D(GL_R32F, 4, 4, values.data());
        ASSERT_NE(texture, 0u);
        EXPECT_EQ(device.Download(texture, GL_RED, 4, 4), values);
        device.DeleteTexture(texture);
        EXPECT_TRUE(device.messages().empty());
    }
    if (before != nullptr) {
        ::setenv("HBAO_GL_TEST_EGL_PLATFORM", saved.c_str(), 1);
    } else {
        ::unsetenv("HBAO_GL_TEST_EGL_PLATFORM");
    }
}

}  // namespace
}  // namespace hbao::testing

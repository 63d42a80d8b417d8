// The GL backend's own behaviour, beside the conformance suite (Tests/Conformance), on Mesa
// llvmpipe through EGL with KHR_debug output on (any error or warning message fails the test):
// the GL state RenderAO touches is restored, bad inputs give a status naming the field, and a
// missing entry point is a status naming it.
#include <gtest/gtest.h>
#include <hbao/GL.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <string>

#include "../Unit/ReferenceHarness.h"
#include "GLTestDevice.h"

namespace hbao::testing {
namespace {

using scenes::Convention;

// The path under test: HBAO_GL_TEST_PATH=fragment forces the fragment path on this context;
// HBAO_GL_TEST_CONTEXT=3.2 asks for a GL 3.2 context, where the fragment path is the only one.
// Mesa makes it a real 3.2 context with MESA_GL_VERSION_OVERRIDE=3.2 and
// MESA_GLSL_VERSION_OVERRIDE=150, set here before the device is made (CTest's ENVIRONMENT
// property, through gtest_discover_tests, keeps only the first of several variables).
bool ForceFragmentPath() {
    const char* v = std::getenv("HBAO_GL_TEST_PATH");
    return v != nullptr && std::strcmp(v, "fragment") == 0;
}

GLTestDevice& Device() {
    static GLTestDevice device = [] {
        const char* v = std::getenv("HBAO_GL_TEST_CONTEXT");
        int major = 4, minor = 5;
        if (v != nullptr && std::strlen(v) == 3) {
            major = v[0] - '0';
            minor = v[2] - '0';
        }
        if (major == 3 && minor == 2) {
            setenv("MESA_GL_VERSION_OVERRIDE", "3.2", 0);
            setenv("MESA_GLSL_VERSION_OVERRIDE", "150", 0);
        }
        return GLTestDevice(major, minor);
    }();
    return device;
}

gl::Context* CreateTestContext(bool timestamps = false) {
    gl::ContextCreateInfo info;
    info.getProcAddress = &GLTestDevice::GetProcAddress;
    info.enableTimestamps = timestamps;
    info.forceFragmentPath = ForceFragmentPath();
    gl::Context* context = nullptr;
    const Result r = gl::CreateContext(info, &context);
    EXPECT_TRUE(r.Ok()) << StatusName(r.status) << ": " << r.detail;
    return context;
}

scenes::Camera CourtyardCamera(Convention c, double aspect) {
    return scenes::LookAt(c, {-2, 3, -6}, {0, 1, 4}, 60, aspect, 0.1, 100);
}

Parameters Fp32() {
    Parameters p;
    p.radius = 2.5f;
    p.depthStorage = DepthStorage::FP32;
    return p;
}

class GLContextTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(Device().ok()) << Device().error();
        Device().ClearMessages();
        context_ = CreateTestContext();
        ASSERT_NE(context_, nullptr);
    }
    void TearDown() override {
        if (context_ != nullptr) context_->Release();
        std::string messages;
        for (const std::string& m : Device().messages())
            messages += m + "\n";
        EXPECT_TRUE(Device().messages().empty()) << messages;
    }

    gl::Context* context_ = nullptr;
};

// Every piece of state RenderAO touches, set to something distinctive first, is the same after:
// bindings (program, vertex array, textures of three targets and samplers on every unit the
// passes use, image units, uniform and storage buffers indexed and generic, the copy-write
// buffer, framebuffers) and the fixed-function state the fragment path and the composite draw
// set (viewport, blend, colour mask, depth, stencil, cull, scissor, polygon mode, the output's
// draw buffers). A custom blend makes the compute path draw too. GetCoverage restores what it
// binds as well.
TEST_F(GLContextTest, RestoresTheStateItTouches) {
    GLTestDevice& d = Device();
    const GLFunctions& gl = d.gl();
    struct {
        scenes::Scene scene = scenes::Courtyard();
        scenes::Camera camera = CourtyardCamera(Convention::GL, 96.0 / 64.0);
        uint32_t width = 96, height = 64;
        Parameters parameters = Fp32();
    } c;
    RunOptions options;
    options.render.width = c.width;
    options.render.height = c.height;
    const ReferenceRun ref = RunReference(c.scene, c.camera, c.parameters, options);
    const GLuint depth = d.CreateTexture2D(GL_DEPTH_COMPONENT32F, c.width, c.height,
                                           ref.scene.hardwareDepth.texels.data(), 1);
    const GLuint out = d.CreateTexture2D(GL_RGBA16F, c.width, c.height);
    const GLuint framebuffer = d.CreateFramebuffer(out);
    const GLuint mine[3] = {d.CreateTexture2D(GL_R8, 4, 4), d.CreateTexture2D(GL_R8, 4, 4),
                            d.CreateTexture2D(GL_RGBA8, 4, 4)};
    GLuint array = 0, buffers[2] = {}, sampler = 0, vertexArray = 0;
    const GLuint program = gl.CreateProgram();
    gl.GenTextures(1, &array);
    gl.GenBuffers(2, buffers);
    gl.GenSamplers(1, &sampler);
    gl.GenVertexArrays(1, &vertexArray);
    gl.BindBuffer(GL_UNIFORM_BUFFER, buffers[0]);
    gl.BufferData(GL_UNIFORM_BUFFER, 256, nullptr, GL_STATIC_DRAW);
    gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, buffers[1]);
    gl.BufferData(GL_SHADER_STORAGE_BUFFER, 256, nullptr, GL_STATIC_DRAW);
    gl.BindBufferRange(GL_UNIFORM_BUFFER, 0, buffers[0], 0, 64);
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buffers[1]);
    gl.BindBuffer(GL_UNIFORM_BUFFER, buffers[1]);
    gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, buffers[0]);
    gl.BindBuffer(GL_COPY_WRITE_BUFFER, buffers[1]);
    for (GLuint unit = 0; unit < 10; ++unit) {
        gl.ActiveTexture(GL_TEXTURE0 + unit);
        gl.BindTexture(GL_TEXTURE_2D, mine[unit % 2]);
        gl.BindTexture(GL_TEXTURE_2D_ARRAY, array);
        gl.BindSampler(unit, unit % 3 == 0 ? sampler : 0);
    }
    gl.ActiveTexture(GL_TEXTURE3);
    const bool compute = !ForceFragmentPath() && d.majorVersion() * 10 + d.minorVersion() >= 43;
    if (compute) {
        gl.BindImageTexture(6, mine[2], 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA8);
        gl.BindImageTexture(5, mine[0], 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R8);
    }
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    const GLenum none = GL_NONE;
    gl.DrawBuffers(1, &none);  // the output framebuffer draws nothing until RenderAO's draw
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    gl.BindVertexArray(vertexArray);
    gl.UseProgram(0);
    gl.Viewport(3, 4, 50, 40);
    for (GLenum cap : {GL_BLEND, GL_DEPTH_TEST, GL_STENCIL_TEST, GL_CULL_FACE, GL_SCISSOR_TEST})
        gl.Enable(cap);
    gl.BlendFunc(GL_SRC_ALPHA, GL_ONE);
    gl.BlendEquation(GL_FUNC_SUBTRACT);
    gl.BlendColor(0.1f, 0.2f, 0.3f, 0.4f);
    gl.ColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
    gl.PolygonMode(GL_FRONT_AND_BACK, GL_LINE);

    struct Snapshot {
        GLint ints[32];
        GLint textures[10], arrays[10], samplers[10];
        GLfloat blendColour[4];
        GLboolean mask[4], enabled[5];
        bool operator==(const Snapshot& o) const { return std::memcmp(this, &o, sizeof(o)) == 0; }
    };
    const auto snapshot = [&] {
        Snapshot s{};
        const GLenum queries[] = {GL_CURRENT_PROGRAM,
                                  GL_ACTIVE_TEXTURE,
                                  GL_DRAW_FRAMEBUFFER_BINDING,
                                  GL_READ_FRAMEBUFFER_BINDING,
                                  GL_UNIFORM_BUFFER_BINDING,
                                  GL_SHADER_STORAGE_BUFFER_BINDING,
                                  GL_COPY_WRITE_BUFFER_BINDING,
                                  GL_VERTEX_ARRAY_BINDING,
                                  GL_BLEND_SRC_RGB,
                                  GL_BLEND_DST_RGB,
                                  GL_BLEND_SRC_ALPHA,
                                  GL_BLEND_DST_ALPHA,
                                  GL_BLEND_EQUATION_RGB,
                                  GL_BLEND_EQUATION_ALPHA,
                                  GL_POLYGON_MODE};
        int n = 0;
        for (GLenum q : queries)
            gl.GetIntegerv(q, &s.ints[n++]);
        gl.GetIntegerv(GL_VIEWPORT, &s.ints[n]);
        n += 4;
        gl.GetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, 0, &s.ints[n++]);
        gl.GetIntegeri_v(GL_SHADER_STORAGE_BUFFER_BINDING, 0, &s.ints[n++]);
        if (compute) {
            gl.GetIntegeri_v(GL_IMAGE_BINDING_NAME, 6, &s.ints[n++]);
            gl.GetIntegeri_v(GL_IMAGE_BINDING_NAME, 5, &s.ints[n++]);
            gl.GetIntegeri_v(GL_IMAGE_BINDING_ACCESS, 6, &s.ints[n++]);
            gl.GetIntegeri_v(GL_IMAGE_BINDING_FORMAT, 5, &s.ints[n++]);
        }
        GLint active = 0, drawFramebuffer = 0;
        gl.GetIntegerv(GL_ACTIVE_TEXTURE, &active);
        for (GLuint unit = 0; unit < 10; ++unit) {
            gl.ActiveTexture(GL_TEXTURE0 + unit);
            gl.GetIntegerv(GL_TEXTURE_BINDING_2D, &s.textures[unit]);
            gl.GetIntegerv(GL_TEXTURE_BINDING_2D_ARRAY, &s.arrays[unit]);
            gl.GetIntegerv(GL_SAMPLER_BINDING, &s.samplers[unit]);
        }
        gl.ActiveTexture(static_cast<GLenum>(active));
        gl.GetFloatv(GL_BLEND_COLOR, s.blendColour);
        gl.GetBooleanv(GL_COLOR_WRITEMASK, s.mask);
        int e = 0;
        for (GLenum cap : {GL_BLEND, GL_DEPTH_TEST, GL_STENCIL_TEST, GL_CULL_FACE, GL_SCISSOR_TEST})
            s.enabled[e++] = gl.IsEnabled(cap);
        // The output framebuffer's draw buffer.
        gl.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFramebuffer);
        gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
        gl.GetIntegerv(GL_DRAW_BUFFER0, &s.ints[n++]);
        gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(drawFramebuffer));
        return s;
    };
    const Snapshot before = snapshot();
    gl::InputData input;
    input.depth.projection = scenes::ToProjection(c.camera);
    input.depthTexture = {GL_TEXTURE_2D, depth, {c.width, c.height, 1}};
    gl::OutputData output;
    output.target.framebuffer = framebuffer;
    output.target.info = {c.width, c.height, 1};
    for (BlendMode mode : {BlendMode::OverwriteRGB, BlendMode::Custom}) {
        output.desc.blendMode = mode;
        const Result r = context_->RenderAO(input, c.parameters, output);
        ASSERT_TRUE(r.Ok()) << StatusName(r.status) << ": " << r.detail;
        const Snapshot after = snapshot();
        EXPECT_TRUE(before == after)
            << "RenderAO (blend mode " << static_cast<int>(mode) << ") left GL state changed";
        EXPECT_EQ(after.textures[1], static_cast<GLint>(mine[1]));
        EXPECT_EQ(after.samplers[3], static_cast<GLint>(sampler));
        EXPECT_EQ(after.ints[6], static_cast<GLint>(buffers[1])) << "copy-write buffer";
        EXPECT_EQ(after.ints[8], GL_SRC_ALPHA);
        EXPECT_EQ(after.ints[15], 3) << "viewport x";
        EXPECT_EQ(after.mask[0], GL_FALSE);
    }
    // Reading the coverage back binds a buffer of its own for a moment.
    CoverageReport coverage;
    ASSERT_TRUE(context_->GetCoverage(&coverage).Ok());
    EXPECT_EQ(coverage.valid, compute);
    EXPECT_TRUE(before == snapshot()) << "GetCoverage left GL state changed";
    // The draw buffer being GL_NONE did not stop the output from being written.
    const std::vector<float> written = d.Download(out, GL_RGBA, c.width, c.height);
    float darkest = 1.0f;
    for (size_t i = 0; i < written.size(); i += 4)
        darkest = std::min(darkest, written[i]);
    EXPECT_LT(darkest, 0.9f);

    // Back to defaults for the other tests.
    gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    for (GLenum cap : {GL_BLEND, GL_DEPTH_TEST, GL_STENCIL_TEST, GL_CULL_FACE, GL_SCISSOR_TEST})
        gl.Disable(cap);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.BlendFunc(GL_ONE, GL_ZERO);
    gl.BlendEquation(GL_FUNC_ADD);
    for (GLuint unit = 0; unit < 10; ++unit)
        gl.BindSampler(unit, 0);
    gl.BindVertexArray(0);
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    gl.DeleteProgram(program);
    gl.DeleteBuffers(2, buffers);
    gl.DeleteSamplers(1, &sampler);
    gl.DeleteVertexArrays(1, &vertexArray);
    gl.DeleteTextures(1, &array);
    d.DeleteFramebuffer(framebuffer);
    for (GLuint t : {depth, out, mine[0], mine[1], mine[2]})
        d.DeleteTexture(t);
}

TEST_F(GLContextTest, BadInputsNameTheField) {
    GLTestDevice& d = Device();
    const GLuint depth = d.CreateTexture2D(GL_DEPTH_COMPONENT32F, 16, 16);
    const GLuint out = d.CreateTexture2D(GL_RGBA16F, 16, 16);
    const GLuint framebuffer = d.CreateFramebuffer(out);
    gl::InputData input;
    input.depth.projection = scenes::ToProjection(CourtyardCamera(Convention::GL, 1.0));
    input.depthTexture = {GL_TEXTURE_2D, depth, {16, 16, 1}};
    gl::OutputData output;
    output.target.framebuffer = framebuffer;
    output.target.info = {16, 16, 1};
    const Parameters p;

    gl::InputData bad = input;
    bad.depthTexture.target = GL_TEXTURE_3D;
    Result r = context_->RenderAO(bad, p, output);
    EXPECT_EQ(r.status, Status::GLInvalidTextureTarget);
    EXPECT_NE(std::strstr(r.detail, "depthTexture.target"), nullptr) << r.detail;

    bad = input;
    bad.depthTexture.name = 987654;
    r = context_->RenderAO(bad, p, output);
    EXPECT_EQ(r.status, Status::GLInvalidTextureObject);
    EXPECT_NE(std::strstr(r.detail, "depthTexture.name"), nullptr) << r.detail;

    // This EGL context has no default framebuffer: framebuffer 0 is incomplete.
    gl::OutputData badOut = output;
    badOut.target.framebuffer = 0;
    r = context_->RenderAO(input, p, badOut);
    EXPECT_EQ(r.status, Status::GLInvalidTextureObject);
    EXPECT_NE(std::strstr(r.detail, "output.target.framebuffer 0 is not complete"), nullptr)
        << r.detail;

    badOut.target.framebuffer = 424242;
    r = context_->RenderAO(input, p, badOut);
    EXPECT_EQ(r.status, Status::GLInvalidTextureObject);
    EXPECT_NE(std::strstr(r.detail, "output.target.framebuffer"), nullptr) << r.detail;

    // What the call says of a texture is checked against the texture.
    bad = input;
    bad.depthTexture.info = {32, 16, 1};
    r = context_->RenderAO(bad, p, output);
    EXPECT_EQ(r.status, Status::InvalidDepthTextureResolution);
    EXPECT_NE(std::strstr(r.detail, "input.depthTexture.info is 32x16 but texture"), nullptr)
        << r.detail;
    // A wrong target can be found without binding (and raising an error) only by GL 4.5's
    // direct state access; the GL 3.2 context has none.
    if (10 * Device().majorVersion() + Device().minorVersion() >= 45) {
        bad = input;
        bad.depthTexture.target = GL_TEXTURE_2D_MULTISAMPLE;
        bad.depthTexture.info.sampleCount = 4;
        r = context_->RenderAO(bad, p, output);
        EXPECT_EQ(r.status, Status::GLInvalidTextureTarget);
        EXPECT_NE(std::strstr(r.detail, "input.depthTexture.target = 0x9100 but texture"), nullptr)
            << r.detail;
    }
    // The output's texture given as the input of view depths: written while it is read.
    bad = input;
    bad.depth.type = DepthType::ViewDepths;
    bad.depthTexture.name = out;
    r = context_->RenderAO(bad, p, output);
    EXPECT_EQ(r.status, Status::OutputAliasesInput);
    EXPECT_NE(std::strstr(r.detail, "which is also input.depthTexture"), nullptr) << r.detail;

    // The context still works after every refusal.
    r = context_->RenderAO(input, p, output);
    EXPECT_TRUE(r.Ok()) << r.detail;
    d.DeleteFramebuffer(framebuffer);
    for (GLuint t : {depth, out})
        d.DeleteTexture(t);
}

TEST(GLContextCreation, MissingEntryPointIsAStatusNamingIt) {
    ASSERT_TRUE(Device().ok()) << Device().error();
    gl::ContextCreateInfo info;
    info.getProcAddress = [](const char* name, void* user) -> void* {
        if (std::strcmp(name, "glBindVertexArray") == 0) return nullptr;
        return GLTestDevice::GetProcAddress(name, user);
    };
    gl::Context* context = nullptr;
    const Result r = gl::CreateContext(info, &context);
    EXPECT_EQ(r.status, Status::GLNullFunctionPointer);
    EXPECT_NE(std::strstr(r.detail, "glBindVertexArray"), nullptr) << r.detail;
    EXPECT_EQ(context, nullptr);

    info.getProcAddress = nullptr;
    EXPECT_EQ(gl::CreateContext(info, &context).status, Status::NullArgument);
}

}  // namespace
}  // namespace hbao::testing

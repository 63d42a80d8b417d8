// The GL backend (compute path, GL 4.3+) against the CPU reference on Mesa llvmpipe through EGL,
// with KHR_debug output on: any error or warning message fails the test. The tolerances are the
// Vulkan backend's (Tests/Vulkan/VulkanConformanceTests.cpp): with FP32 depth storage
// |GPU - reference| <= 1/255 on at least 99.9 % of values and <= 4/255 everywhere; with FP16
// storage 1/255 on 99.5 %. Also: the GL state RenderAO touches is restored, bad inputs give a
// status naming the field, and a missing entry point is a status naming it.
#include <gtest/gtest.h>
#include <hbao/GL.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "../Unit/ConformanceChecks.h"
#include "../Unit/ReferenceHarness.h"
#include "GLTestDevice.h"
#include "RHI/GL/GLContext.h"

namespace hbao::testing {
namespace {

using core::TargetId;
using reference::Float4;
using scenes::Convention;

// The path under test: HBAO_GL_TEST_PATH=fragment forces the fragment path on this context;
// HBAO_GL_TEST_CONTEXT=3.2 (with Mesa's MESA_GL_VERSION_OVERRIDE=3.2 and
// MESA_GLSL_VERSION_OVERRIDE=150, as CMake sets them) asks for a GL 3.2 context, where the
// fragment path is the only one.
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

// A multisampled R32F texture holding every sample of `values` (width x height x samples):
// one full-screen draw per sample with the sample mask selecting it, each fragment reading its
// sample's value from a (width * samples) x height texture.
GLuint UploadSamples(GLTestDevice& d, const reference::Image<float>& values) {
    const GLFunctions& gl = d.gl();
    const uint32_t w = values.width, h = values.height, n = values.sampleCount;
    std::vector<float> flat(size_t{w} * n * h);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x)
            for (uint32_t s = 0; s < n; ++s)
                flat[(size_t{y} * w + x) * n + s] = values.At(x, y, s);
    const GLuint source = d.CreateTexture2D(GL_R32F, w * n, h, flat.data(), 1);
    const GLuint target = d.CreateTexture2DMultisample(GL_R32F, w, h, n);
    const GLuint framebuffer = d.CreateFramebuffer(target);
    const char* vertex =
        "#version 150 core\nvoid main() { vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);"
        " gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0); }\n";
    const char* fragment =
        "#version 150 core\nuniform sampler2D values; uniform int sampleIndex; uniform int count;"
        " out vec4 colour; void main() { ivec2 p = ivec2(gl_FragCoord.xy);"
        " colour = vec4(texelFetch(values, ivec2(p.x * count + sampleIndex, p.y), 0).r); }\n";
    GLuint program = gl.CreateProgram();
    const std::pair<GLenum, const char*> stages[] = {{GL_VERTEX_SHADER, vertex},
                                                     {GL_FRAGMENT_SHADER, fragment}};
    for (const auto& [stage, text] : stages) {
        const GLuint shader = gl.CreateShader(stage);
        gl.ShaderSource(shader, 1, &text, nullptr);
        gl.CompileShader(shader);
        gl.AttachShader(program, shader);
        gl.DeleteShader(shader);
    }
    gl.LinkProgram(program);
    GLuint vertexArray = 0;
    gl.GenVertexArrays(1, &vertexArray);
    gl.BindVertexArray(vertexArray);
    gl.UseProgram(program);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, source);
    gl.Uniform1i(gl.GetUniformLocation(program, "values"), 0);
    gl.Uniform1i(gl.GetUniformLocation(program, "count"), static_cast<GLint>(n));
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    gl.Viewport(0, 0, static_cast<GLsizei>(w), static_cast<GLsizei>(h));
    gl.Enable(GL_SAMPLE_MASK);
    for (uint32_t s = 0; s < n; ++s) {
        gl.SampleMaski(0, 1u << s);
        gl.Uniform1i(gl.GetUniformLocation(program, "sampleIndex"), static_cast<GLint>(s));
        gl.DrawArrays(GL_TRIANGLES, 0, 3);
    }
    gl.Disable(GL_SAMPLE_MASK);
    gl.SampleMaski(0, ~0u);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    gl.UseProgram(0);
    gl.BindVertexArray(0);
    gl.DeleteVertexArrays(1, &vertexArray);
    gl.DeleteProgram(program);
    d.DeleteFramebuffer(framebuffer);
    d.DeleteTexture(source);
    return target;
}

struct Case {
    std::string name;
    scenes::Scene scene = scenes::Courtyard();
    scenes::Camera camera;
    uint32_t width = 96, height = 64;
    Parameters parameters;
    RunOptions options;
    GLenum outputFormat = GL_RGBA32F;
    uint32_t inputSamples = 1;   // > 1: a multisampled R32F depth whose samples 1.. are wrong
    uint32_t outputSamples = 1;  // > 1: a multisampled output, resolved to compare (its samples
                                 // all hold the pixel's value, so the resolve is that value)
};

scenes::Camera CourtyardCamera(Convention c, double aspect) {
    return scenes::LookAt(c, {-2, 3, -6}, {0, 1, 4}, 60, aspect, 0.1, 100);
}

Parameters Fp32() {
    Parameters p;
    p.radius = 2.5f;
    p.depthStorage = DepthStorage::FP32;
    return p;
}

Case Base(const char* name) {
    Case c;
    c.name = name;
    c.camera = CourtyardCamera(Convention::GL, 96.0 / 64.0);
    c.parameters = Fp32();
    return c;
}

class GLConformance : public ::testing::Test {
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

    void Run(const Case& c) {
        std::printf(
            "  case %s (%ux%u) on %s, GL %d.%d, %s path\n", c.name.c_str(), c.width, c.height,
            Device().renderer().c_str(), Device().majorVersion(), Device().minorVersion(),
            ForceFragmentPath() || Device().majorVersion() * 10 + Device().minorVersion() < 43
                ? "fragment"
                : "compute");
        RunOptions options = c.options;
        options.render.width = c.width;
        options.render.height = c.height;
        options.outputSampleCount = c.outputSamples;
        options.render.sampleCount = c.inputSamples;
        const ReferenceRun ref = RunReference(c.scene, c.camera, c.parameters, options);
        ASSERT_TRUE(ref.result.Ok()) << ref.result.detail;
        GLTestDevice& d = Device();
        const bool view = options.depthType == DepthType::ViewDepths;
        const GLenum depthFormat = view ? GL_R32F : GL_DEPTH_COMPONENT32F;
        const auto& depthData = view ? ref.scene.viewDepth : ref.scene.hardwareDepth;
        const bool msaaInput = c.inputSamples > 1;
        const GLuint depth = msaaInput ? UploadSamples(d, depthData)
                                       : d.CreateTexture2D(depthFormat, c.width, c.height,
                                                           depthData.texels.data(), 1);
        const GLenum inputTarget = msaaInput ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D;
        GLuint second = 0, normals = 0;
        gl::InputData input;
        input.depth.type = options.depthType;
        input.depth.projection = scenes::ToProjection(c.camera);
        input.depth.metersToViewSpaceUnits = options.metersToViewSpaceUnits;
        input.depth.viewport = options.viewport;
        input.depthTexture = {inputTarget, depth, {c.width, c.height, c.inputSamples}};
        if (options.provideSecondLayer) {
            const auto& data = view ? ref.scene.secondViewDepth : ref.scene.secondHardwareDepth;
            second = d.CreateTexture2D(depthFormat, c.width, c.height, data.texels.data(), 1);
            input.secondDepthTexture = {GL_TEXTURE_2D, second, {c.width, c.height, 1}};
        }
        if (options.inputNormals) {
            std::vector<float> rgba;
            for (const Float4& n : ref.scene.worldNormals.texels)
                rgba.insert(rgba.end(), {n.r, n.g, n.b, n.a});
            normals = d.CreateTexture2D(GL_RGBA32F, c.width, c.height, rgba.data(), 4);
            input.normals.enable = true;
            input.normals.worldToView = scenes::ToMatrix4(c.camera.view);
            input.normals.decodeScale = 2.0f;
            input.normals.decodeBias = -1.0f;
            input.normalTexture = {GL_TEXTURE_2D, normals, {c.width, c.height, 1}};
        }
        const Float4 k = options.outputClear;
        std::vector<float> clear;
        for (uint32_t i = 0; i < c.width * c.height; ++i)
            clear.insert(clear.end(), {k.r, k.g, k.b, k.a});
        const bool msaa = c.outputSamples > 1;
        const GLuint out =
            msaa ? d.CreateTexture2DMultisample(c.outputFormat, c.width, c.height, c.outputSamples)
                 : d.CreateTexture2D(c.outputFormat, c.width, c.height, clear.data(), 4);
        const GLuint framebuffer = d.CreateFramebuffer(out);
        const GLFunctions& gl = d.gl();
        if (msaa) {
            gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
            gl.ClearColor(k.r, k.g, k.b, k.a);
            gl.Clear(GL_COLOR_BUFFER_BIT);
            gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
        }
        gl::OutputData output;
        output.desc = options.output;
        output.framebuffer = framebuffer;
        output.info = {c.width, c.height, c.outputSamples};

        const Result result = context_->RenderAO(input, c.parameters, output);
        ASSERT_TRUE(result.Ok()) << StatusName(result.status) << ": " << result.detail;
        CompareViewDepths(ref);

        GLuint resolved = out, resolvedFramebuffer = 0;
        if (msaa) {
            resolved = d.CreateTexture2D(c.outputFormat, c.width, c.height);
            resolvedFramebuffer = d.CreateFramebuffer(resolved);
            gl.BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
            gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolvedFramebuffer);
            const GLint w = static_cast<GLint>(c.width), h = static_cast<GLint>(c.height);
            gl.BlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
            gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
            gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
        }
        const std::vector<float> gpuOut = d.Download(resolved, GL_RGBA, c.width, c.height);
        if (msaa) {
            d.DeleteFramebuffer(resolvedFramebuffer);
            d.DeleteTexture(resolved);
        }
        ASSERT_EQ(gpuOut.size(), size_t{c.width} * c.height * 4);
        std::vector<double> gpuValues, cpuValues;
        for (uint32_t y = 0; y < c.height; ++y) {
            for (uint32_t x = 0; x < c.width; ++x) {
                const Float4& t = ref.output.At(x, y, 0);
                const float* g = &gpuOut[(size_t{y} * c.width + x) * 4];
                for (int ch = 0; ch < 4; ++ch) {
                    gpuValues.push_back(g[ch]);
                    cpuValues.push_back(ch == 0 ? t.r : ch == 1 ? t.g : ch == 2 ? t.b : t.a);
                }
            }
        }
        const Figures f = Compare(gpuValues, cpuValues);
        if (c.parameters.depthStorage == DepthStorage::FP32) {
            ExpectConforms("output", f);
        } else {
            ExpectConformsWithFp16Storage("output", f);
        }
        d.DeleteFramebuffer(framebuffer);
        for (GLuint t : {depth, second, normals, out})
            if (t != 0) d.DeleteTexture(t);
    }

    void CompareViewDepths(const ReferenceRun& ref) {
        const gl::GLTargetSet* targets = gl::LastTargetSet(context_);
        ASSERT_NE(targets, nullptr);
        const gl::GLTarget* t = targets->Find(TargetId::ViewDepth);
        if (t == nullptr) return;
        // Layer 0 of the array, read through a one-layer framebuffer-free path: GetTexImage of
        // the whole array, then the first layer.
        const GLFunctions& gl = Device().gl();
        std::vector<float> all(size_t{t->desc.width} * t->desc.height * t->desc.layers);
        GLint previous = 0;
        gl.GetIntegerv(GL_TEXTURE_BINDING_2D_ARRAY, &previous);
        gl.BindTexture(GL_TEXTURE_2D_ARRAY, t->texture);
        gl.GetTexImage(GL_TEXTURE_2D_ARRAY, 0, GL_RED, GL_FLOAT, all.data());
        gl.BindTexture(GL_TEXTURE_2D_ARRAY, static_cast<GLuint>(previous));
        ExpectSameDepths("ViewDepth", all, ref.passes.viewDepth[0].texels);
    }

    gl::Context* context_ = nullptr;
};

TEST_F(GLConformance, DefaultParametersFp32) {
    Run(Base("default-fp32"));
}

TEST_F(GLConformance, NoBlur) {
    Case c = Base("no-blur");
    c.parameters.blur.enable = false;
    Run(c);
}

TEST_F(GLConformance, StepCountEightAndClampToBorder) {
    Case c = Base("steps8-border");
    c.parameters.stepCount = StepCount::Eight;
    c.parameters.depthClampMode = DepthClampMode::ClampToBorder;
    Run(c);
}

TEST_F(GLConformance, Fp16Storage) {
    Case c = Base("fp16");
    c.parameters.depthStorage = DepthStorage::FP16;
    Run(c);
}

TEST_F(GLConformance, DualLayer) {
    Case c = Base("dual-layer");
    c.parameters.enableDualLayerAO = true;
    c.options.provideSecondLayer = true;
    Run(c);
}

TEST_F(GLConformance, InputNormals) {
    Case c = Base("input-normals");
    c.options.inputNormals = true;
    Run(c);
}

TEST_F(GLConformance, ViewDepthsInput) {
    Case c = Base("view-depths");
    c.options.depthType = DepthType::ViewDepths;
    Run(c);
}

TEST_F(GLConformance, ForegroundBackgroundAndDepthThreshold) {
    Case c = Base("fg-bg-threshold");
    c.parameters.foregroundAO.enable = true;
    c.parameters.foregroundAO.foregroundViewDepth = 4.0f;
    c.parameters.backgroundAO.enable = true;
    c.parameters.backgroundAO.backgroundViewDepth = 12.0f;
    c.parameters.depthThreshold.enable = true;
    c.parameters.depthThreshold.maxViewDepth = 20.0f;
    c.parameters.depthThreshold.sharpness = 50.0f;
    Run(c);
}

TEST_F(GLConformance, ViewportSubRectangleAndMultiplyBlend) {
    Case c = Base("viewport-multiply");
    c.options.viewport = Viewport{true, 9, 5, 70, 51, 0.0f, 1.0f};
    c.options.output.blendMode = BlendMode::MultiplyRGB;
    c.outputFormat = GL_RGBA16F;
    Run(c);
}

TEST_F(GLConformance, Rgba8OutputAndPowerExponent) {
    Case c = Base("rgba8-power");
    c.parameters.powerExponent = 2.0f;
    c.outputFormat = GL_RGBA8;
    Run(c);
}

TEST_F(GLConformance, DebugNormalsView) {
    Case c = Base("debug-normals");
    c.options.output.renderMask = RenderMask::DebugNormals;
    Run(c);
}

// Custom blend states go through the composite draw (on the compute path as on the fragment path):
// the default (dst * AO), a write mask, constant / reverse-subtract / max on a multisampled
// output without blur, over a viewport.
TEST_F(GLConformance, CustomBlendStates) {
    Case c = Base("custom-multiply");
    c.options.output.blendMode = BlendMode::Custom;
    Run(c);
    c.name = "custom-red-only";
    c.options.output.customBlend.blendEnable = false;
    c.options.output.customBlend.writeMask = 0x1;
    Run(c);
    c.name = "custom-constant-msaa-noblur";
    c.options.output.customBlend = CustomBlendState{true,
                                                    BlendFactor::ConstantColor,
                                                    BlendFactor::One,
                                                    BlendOp::ReverseSubtract,
                                                    BlendFactor::Zero,
                                                    BlendFactor::One,
                                                    BlendOp::Max,
                                                    0xF,
                                                    {0.5f, 0.25f, 1.0f, 0.0f}};
    c.parameters.blur.enable = false;
    c.outputSamples = 4;
    c.outputFormat = GL_RGBA16F;
    c.options.viewport = Viewport{true, 5, 3, 80, 56, 0.0f, 1.0f};
    Run(c);
}

// Multisampled inputs are read at sample 0: the other samples hold a wrong depth on purpose.
TEST_F(GLConformance, MultisampledInputAndOutput) {
    Case c = Base("msaa-in4-out4");
    c.inputSamples = 4;
    c.outputSamples = 4;
    c.outputFormat = GL_RGBA16F;
    Run(c);
}

TEST_F(GLConformance, MultisampledOutput) {
    Case c = Base("msaa-out4");
    c.outputSamples = 4;
    c.outputFormat = GL_RGBA16F;
    Run(c);
}

// Every piece of state RenderAO touches, set to something distinctive first, is the same after:
// bindings (program, vertex array, textures of three targets and samplers on every unit the
// passes use, image units, uniform and storage buffers indexed and generic, framebuffers) and
// the fixed-function state the fragment path and the composite draw set (viewport, blend,
// colour mask, depth, stencil, cull, scissor, polygon mode, the output's draw buffers). A
// custom blend makes the compute path draw too.
TEST_F(GLConformance, RestoresTheStateItTouches) {
    GLTestDevice& d = Device();
    const GLFunctions& gl = d.gl();
    Case c = Base("state");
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
        GLint ints[24];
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
    output.framebuffer = framebuffer;
    output.info = {c.width, c.height, 1};
    for (BlendMode mode : {BlendMode::OverwriteRGB, BlendMode::Custom}) {
        output.desc.blendMode = mode;
        const Result r = context_->RenderAO(input, c.parameters, output);
        ASSERT_TRUE(r.Ok()) << StatusName(r.status) << ": " << r.detail;
        const Snapshot after = snapshot();
        EXPECT_TRUE(before == after)
            << "RenderAO (blend mode " << static_cast<int>(mode) << ") left GL state changed";
        EXPECT_EQ(after.textures[1], static_cast<GLint>(mine[1]));
        EXPECT_EQ(after.samplers[3], static_cast<GLint>(sampler));
        EXPECT_EQ(after.ints[7], GL_SRC_ALPHA);
        EXPECT_EQ(after.ints[14], 3) << "viewport x";
        EXPECT_EQ(after.mask[0], GL_FALSE);
    }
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

TEST_F(GLConformance, BadInputsNameTheField) {
    GLTestDevice& d = Device();
    const GLuint depth = d.CreateTexture2D(GL_DEPTH_COMPONENT32F, 16, 16);
    const GLuint out = d.CreateTexture2D(GL_RGBA16F, 16, 16);
    const GLuint framebuffer = d.CreateFramebuffer(out);
    gl::InputData input;
    input.depth.projection = scenes::ToProjection(CourtyardCamera(Convention::GL, 1.0));
    input.depthTexture = {GL_TEXTURE_2D, depth, {16, 16, 1}};
    gl::OutputData output;
    output.framebuffer = framebuffer;
    output.info = {16, 16, 1};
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
    badOut.framebuffer = 0;
    r = context_->RenderAO(input, p, badOut);
    EXPECT_EQ(r.status, Status::GLInvalidTextureObject);
    EXPECT_NE(std::strstr(r.detail, "output.framebuffer 0 is not complete"), nullptr) << r.detail;

    badOut.framebuffer = 424242;
    r = context_->RenderAO(input, p, badOut);
    EXPECT_EQ(r.status, Status::GLInvalidTextureObject);
    EXPECT_NE(std::strstr(r.detail, "output.framebuffer"), nullptr) << r.detail;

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

TEST(GLContextCreation, TimestampsGivePerPassTimes) {
    ASSERT_TRUE(Device().ok()) << Device().error();
    gl::Context* context = CreateTestContext(true);
    ASSERT_NE(context, nullptr);
    GLTestDevice& d = Device();
    Case c = Base("timings");
    RunOptions options;
    options.render.width = c.width;
    options.render.height = c.height;
    const ReferenceRun ref = RunReference(c.scene, c.camera, c.parameters, options);
    const GLuint depth = d.CreateTexture2D(GL_DEPTH_COMPONENT32F, c.width, c.height,
                                           ref.scene.hardwareDepth.texels.data(), 1);
    const GLuint out = d.CreateTexture2D(GL_RGBA16F, c.width, c.height);
    const GLuint framebuffer = d.CreateFramebuffer(out);
    gl::InputData input;
    input.depth.projection = scenes::ToProjection(c.camera);
    input.depthTexture = {GL_TEXTURE_2D, depth, {c.width, c.height, 1}};
    gl::OutputData output;
    output.framebuffer = framebuffer;
    output.info = {c.width, c.height, 1};
    ASSERT_TRUE(context->RenderAO(input, c.parameters, output).Ok());
    d.Finish();
    PassTimings t;
    ASSERT_TRUE(context->GetCallTimings(0, &t).Ok());
    ASSERT_TRUE(t.valid);
    EXPECT_EQ(t.count, 4u);  // LinearizeDepth, CoarseAO, BlurX, BlurY
    double sum = 0.0;
    for (uint32_t i = 0; i < t.count; ++i) {
        std::printf("    %-14s %.3f ms\n", t.passes[i].pass, t.passes[i].milliseconds);
        EXPECT_GE(t.passes[i].milliseconds, 0.0);
        sum += t.passes[i].milliseconds;
    }
    EXPECT_STREQ(t.passes[1].pass, "CoarseAO");
    EXPECT_NEAR(sum, t.totalMilliseconds, 1e-9);
    EXPECT_GT(t.totalMilliseconds, 0.0);
    EXPECT_GT(context->GetAllocatedGpuMemoryBytes(), 0u);
    context->Release();
    d.DeleteFramebuffer(framebuffer);
    d.DeleteTexture(depth);
    d.DeleteTexture(out);
    EXPECT_TRUE(d.messages().empty());
}

}  // namespace
}  // namespace hbao::testing

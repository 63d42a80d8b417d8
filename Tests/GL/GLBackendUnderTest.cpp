// The GL backend under test, on Mesa llvmpipe through EGL with KHR_debug output on: the compute
// path (GL 4.3+), the fragment path forced on the same context, and the fragment path on a real
// GL 3.2 context (Mesa's version overrides: GLSL 1.50, where the path needs its three extensions).
#include <hbao/GL.h>

#include <cstdlib>
#include <cstring>
#include <utility>

#include "../Conformance/BackendUnderTest.h"
#include "GLTestDevice.h"
#include "RHI/GL/GLContext.h"

namespace hbao::testing {
namespace {

// One GL device per process (GLTestDevice.h), shared by the paths, made for the first path asked
// for: a GL 3.2 context for the GL 3.2 path, else 4.5. Mesa makes a 3.2 context real only with
// MESA_GL_VERSION_OVERRIDE=3.2 and MESA_GLSL_VERSION_OVERRIDE=150, read when a context is
// created and applying to every context of the process: they are set here, before the first
// one (a value the environment already gives is kept). CTest runs each test in a process of its
// own; a run of several paths in one process skips the paths its device cannot serve.
std::shared_ptr<GLTestDevice> SharedDevice(GLPath path) {
    static std::weak_ptr<GLTestDevice> shared;
    std::shared_ptr<GLTestDevice> device = shared.lock();
    if (device == nullptr) {
        const bool gl32 = path == GLPath::GL32;
        if (gl32) {
            setenv("MESA_GL_VERSION_OVERRIDE", "3.2", 0);
            setenv("MESA_GLSL_VERSION_OVERRIDE", "150", 0);
        }
        device = std::make_shared<GLTestDevice>(gl32 ? 3 : 4, gl32 ? 2 : 5);
        shared = device;
    }
    return device;
}

GLenum ToGL(OutputFormat f) {
    switch (f) {
        case OutputFormat::RGBA32F:
            return GL_RGBA32F;
        case OutputFormat::RGBA16F:
            return GL_RGBA16F;
        case OutputFormat::RGBA8:
            return GL_RGBA8;
    }
    return GL_NONE;
}

// What Source/RHI/GL creates as a GL_TEXTURE_2D_ARRAY (the passes sample these as arrays).
bool IsLayered(const core::InternalTarget& t) {
    return t.layers > 1 || t.id == core::TargetId::ViewDepth ||
           t.id == core::TargetId::SliceDepth || t.id == core::TargetId::SliceAO;
}

GLuint LinkProgram(const GLFunctions& gl, const char* vertex, const char* fragment) {
    const GLuint program = gl.CreateProgram();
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
    return program;
}

constexpr const char* kFullScreenVertex =
    "#version 150 core\nvoid main() { vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);"
    " gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0); }\n";

// Draws a full-screen triangle with `program` into `framebuffer` (width x height), with a
// vertex array of its own; `each` sets what differs per draw (draws of them).
template <typename Each>
void DrawFullScreen(const GLFunctions& gl, GLuint program, GLuint framebuffer, uint32_t width,
                    uint32_t height, uint32_t draws, Each each) {
    GLuint vertexArray = 0;
    gl.GenVertexArrays(1, &vertexArray);
    gl.BindVertexArray(vertexArray);
    gl.UseProgram(program);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    gl.Viewport(0, 0, static_cast<GLsizei>(width), static_cast<GLsizei>(height));
    for (uint32_t i = 0; i < draws; ++i) {
        each(i);
        gl.DrawArrays(GL_TRIANGLES, 0, 3);
    }
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    gl.UseProgram(0);
    gl.BindVertexArray(0);
    gl.DeleteVertexArrays(1, &vertexArray);
}

class GLBackend final : public BackendUnderTest {
public:
    explicit GLBackend(GLPath path) : path_(path), device_(SharedDevice(path)) {}
    ~GLBackend() override {
        ReleaseFrame();
        ReleaseContext();
    }

    std::string Name() const override {
        switch (path_) {
            case GLPath::Compute:
                return "GLCompute";
            case GLPath::ForcedFragment:
                return "GLFragment";
            case GLPath::GL32:
                return "GL32";
        }
        return "?";
    }
    std::string Describe() const override {
        return "GL " + std::to_string(device_->majorVersion()) + "." +
               std::to_string(device_->minorVersion()) + " on " + device_->renderer() + ", " +
               (Compute() ? "compute" : "fragment") + " path";
    }
    std::string DeviceError() const override { return device_->ok() ? "" : device_->error(); }
    // llvmpipe's own heap moved by 1.04 MB once on the fragment path over the soak (a clean-clone
    // CI run on the 2-core machine, 370.12 -> 371.16 MB, with a build running beside it; 300.2 ->
    // 300.2 MB in five runs alone or beside a build), where the backend allocates nothing a call
    // (GLSteadyState.RenderAOCreatesAndAllocatesNothing runs that path too).
    double DriverHeapAllowanceBytes() const override { return Compute() ? 1e6 : 2e6; }
    std::string NotRunnableHere() const override {
        const std::string version =
            std::to_string(device_->majorVersion()) + "." + std::to_string(device_->minorVersion());
        const bool gl32 = Version() < 43;
        if (path_ == GLPath::GL32 && !gl32) {
            return "this process's GL context is " + version +
                   ", not 3.2: another GL path came first, or the driver is not Mesa (whose "
                   "version override applies to the whole process); run the GL32 tests alone "
                   "(CTest does, one test a process; --gtest_filter='*GL32*')";
        }
        if (path_ != GLPath::GL32 && gl32) {
            return "this process's GL context is " + version +
                   " (the GL32 tests came first): run these in another process (CTest does)";
        }
        return {};
    }

    Result CreateContext(const ContextOptions& options) override {
        ReleaseContext();
        gl::ContextCreateInfo info;
        info.getProcAddress = &GLTestDevice::GetProcAddress;
        info.enableTimestamps = options.timestamps;
        info.blurPasses = options.blurPasses;
        info.forceFragmentPath = path_ == GLPath::ForcedFragment;
        return gl::CreateContext(info, &context_);
    }
    void ReleaseContext() override {
        if (context_ != nullptr) context_->Release();
        context_ = nullptr;
    }
    ContextBase* Context() override { return context_; }
    Result GetTimings(PassTimings* t) override { return context_->GetTimings(t); }
    Result GetCallTimings(uint64_t call, PassTimings* t) override {
        return context_->GetCallTimings(call, t);
    }
    void WaitIdle() override { device_->Finish(); }

    Result Render(const TestFrame& frame, const Parameters& parameters) override {
        ReleaseFrame();
        GLTestDevice& d = *device_;
        const GLFunctions& gl = d.gl();
        const DepthImage& di = frame.depthImage;
        const uint32_t w = di.width, h = di.height;
        depth_ = Upload(di);
        depthFormat_ = di.format;
        width_ = w;
        height_ = h;
        gl::InputData input;
        input.depth = frame.depth;
        input.depthTexture = {di.samples > 1 ? GLenum(GL_TEXTURE_2D_MULTISAMPLE) : GL_TEXTURE_2D,
                              depth_,
                              {w, h, di.samples}};
        if (frame.secondDepthImage.texels != nullptr) {
            second_ = Upload(frame.secondDepthImage);
            input.secondDepthTexture = {GL_TEXTURE_2D, second_, {w, h, 1}};
        }
        if (frame.normalTexels != nullptr) {
            std::vector<float> rgba;
            for (const reference::Float4& n : *frame.normalTexels)
                rgba.insert(rgba.end(), {n.r, n.g, n.b, n.a});
            normals_ = d.CreateTexture2D(GL_RGBA32F, w, h, rgba.data(), 4);
            input.normals = frame.normals;
            input.normalTexture = {GL_TEXTURE_2D, normals_, {w, h, 1}};
        }
        const reference::Float4& k = frame.outputClear;
        outputSamples_ = frame.outputSamples;
        const GLenum format = ToGL(frame.outputFormat);
        if (outputSamples_ > 1) {
            out_ = d.CreateTexture2DMultisample(format, w, h, outputSamples_);
            framebuffer_ = d.CreateFramebuffer(out_);
            gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_);
            gl.ClearColor(k.r, k.g, k.b, k.a);
            gl.Clear(GL_COLOR_BUFFER_BIT);
            gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
        } else {
            std::vector<float> clear;
            for (uint32_t i = 0; i < w * h; ++i)
                clear.insert(clear.end(), {k.r, k.g, k.b, k.a});
            out_ = d.CreateTexture2D(format, w, h, clear.data(), 4);
            framebuffer_ = d.CreateFramebuffer(out_);
        }
        gl::OutputData output;
        output.desc = frame.output;
        output.target.framebuffer = framebuffer_;
        output.target.info = {w, h, outputSamples_};
        return context_->RenderAO(input, parameters, output);
    }

    void ReleaseFrame() override {
        if (framebuffer_ != 0) device_->DeleteFramebuffer(framebuffer_);
        for (GLuint t : {depth_, second_, normals_, out_})
            if (t != 0) device_->DeleteTexture(t);
        framebuffer_ = depth_ = second_ = normals_ = out_ = 0;
    }

    std::vector<float> ReadOutput() override {
        if (outputSamples_ == 1) return device_->Download(out_, GL_RGBA, width_, height_);
        return ReadSamples();
    }
    std::vector<float> ReadStoredDepth() override {
        return device_->Download(depth_,
                                 depthFormat_ == DepthFormat::D32 ? GL_DEPTH_COMPONENT : GL_RED,
                                 width_, height_);
    }

    const core::InternalTarget* FindTarget(core::TargetId id) override {
        const gl::GLTarget* t = Target(id);
        return t != nullptr ? &t->desc : nullptr;
    }
    std::vector<float> ReadTarget(core::TargetId id, uint32_t layer) override {
        const gl::GLTarget* t = Target(id);
        if (t == nullptr) return {};
        const GLFunctions& gl = device_->gl();
        Barrier();
        const size_t channels = core::ChannelCount(t->desc.format);
        const size_t layerSize = size_t{t->desc.width} * t->desc.height * channels;
        const GLenum target = IsLayered(t->desc) ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_2D;
        std::vector<float> all(layerSize * (IsLayered(t->desc) ? t->desc.layers : 1));
        GLint previous = 0;
        gl.GetIntegerv(
            target == GL_TEXTURE_2D_ARRAY ? GL_TEXTURE_BINDING_2D_ARRAY : GL_TEXTURE_BINDING_2D,
            &previous);
        gl.BindTexture(target, t->texture);
        gl.GetTexImage(target, 0,
                       channels == 4   ? GL_RGBA
                       : channels == 2 ? GL_RG
                                       : GL_RED,
                       GL_FLOAT, all.data());
        gl.BindTexture(target, static_cast<GLuint>(previous));
        return {all.begin() + static_cast<ptrdiff_t>(layerSize * layer),
                all.begin() + static_cast<ptrdiff_t>(layerSize * (layer + 1))};
    }
    bool ReadTiles(std::vector<uint32_t>* keys, uint32_t* tileCount) override {
        const gl::GLTargetSet* set = gl::LastTargetSet(context_);
        if (set == nullptr || set->tiles == 0 || set->tileCount == 0) return false;
        const auto getBufferSubData = reinterpret_cast<PFNGLGETBUFFERSUBDATAPROC>(
            GLTestDevice::GetProcAddress("glGetBufferSubData", nullptr));
        if (getBufferSubData == nullptr) return false;
        const GLFunctions& gl = device_->gl();
        Barrier();
        *tileCount = set->tileCount;
        keys->assign(size_t{set->tileCount} * 2, 0u);
        GLint previous = 0;
        gl.GetIntegerv(GL_COPY_READ_BUFFER_BINDING, &previous);
        gl.BindBuffer(GL_COPY_READ_BUFFER, set->tiles);
        getBufferSubData(GL_COPY_READ_BUFFER, 0,
                         static_cast<GLsizeiptr>(keys->size() * sizeof(uint32_t)), keys->data());
        gl.BindBuffer(GL_COPY_READ_BUFFER, static_cast<GLuint>(previous));
        return true;
    }

    std::vector<std::string> TakeMessages() override {
        std::vector<std::string> m = device_->messages();
        device_->ClearMessages();
        return m;
    }

private:
    int Version() const { return device_->majorVersion() * 10 + device_->minorVersion(); }
    bool Compute() const { return path_ == GLPath::Compute && Version() >= 43; }
    // Shader image stores and buffer writes become visible to the reads after it (GL 4.2+; the
    // 3.2 path writes through framebuffers only).
    void Barrier() {
        if (Version() >= 42) device_->gl().MemoryBarrier(GL_ALL_BARRIER_BITS);
    }

    GLuint Upload(const DepthImage& di) {
        if (di.samples > 1) return UploadSamples(di);
        return device_->CreateTexture2D(
            di.format == DepthFormat::D32 ? GL_DEPTH_COMPONENT32F : GL_R32F, di.width, di.height,
            di.texels->data(), 1);
    }

    // A multisampled R32F texture holding every sample of the image: one full-screen draw per
    // sample with the sample mask selecting it, each fragment reading its sample's value from a
    // (width * samples) x height texture.
    GLuint UploadSamples(const DepthImage& di) {
        GLTestDevice& d = *device_;
        const GLFunctions& gl = d.gl();
        const uint32_t w = di.width, h = di.height, n = di.samples;
        const GLuint source = d.CreateTexture2D(GL_R32F, w * n, h, di.texels->data(), 1);
        const GLuint target = d.CreateTexture2DMultisample(GL_R32F, w, h, n);
        const GLuint framebuffer = d.CreateFramebuffer(target);
        const GLuint program = LinkProgram(
            gl, kFullScreenVertex,
            "#version 150 core\nuniform sampler2D values; uniform int sampleIndex;"
            " uniform int count; out vec4 colour; void main() { ivec2 p = ivec2(gl_FragCoord.xy);"
            " colour = vec4(texelFetch(values, ivec2(p.x * count + sampleIndex, p.y), 0).r); }\n");
        gl.UseProgram(program);
        gl.ActiveTexture(GL_TEXTURE0);
        gl.BindTexture(GL_TEXTURE_2D, source);
        gl.Uniform1i(gl.GetUniformLocation(program, "values"), 0);
        gl.Uniform1i(gl.GetUniformLocation(program, "count"), static_cast<GLint>(n));
        gl.Enable(GL_SAMPLE_MASK);
        DrawFullScreen(gl, program, framebuffer, w, h, n, [&](uint32_t s) {
            gl.SampleMaski(0, 1u << s);
            gl.Uniform1i(gl.GetUniformLocation(program, "sampleIndex"), static_cast<GLint>(s));
        });
        gl.Disable(GL_SAMPLE_MASK);
        gl.SampleMaski(0, ~0u);
        gl.BindTexture(GL_TEXTURE_2D, 0);
        gl.DeleteProgram(program);
        d.DeleteFramebuffer(framebuffer);
        d.DeleteTexture(source);
        return target;
    }

    // Every sample of the multisampled output: a (width * samples) x height RGBA32F texture
    // drawn with texelFetch of each sample, then read back.
    std::vector<float> ReadSamples() {
        GLTestDevice& d = *device_;
        const GLFunctions& gl = d.gl();
        const uint32_t n = outputSamples_;
        const GLuint flat = d.CreateTexture2D(GL_RGBA32F, width_ * n, height_);
        const GLuint framebuffer = d.CreateFramebuffer(flat);
        const GLuint program = LinkProgram(
            gl, kFullScreenVertex,
            "#version 150 core\nuniform sampler2DMS source; uniform int count; out vec4 colour;"
            " void main() { ivec2 p = ivec2(gl_FragCoord.xy);"
            " colour = texelFetch(source, ivec2(p.x / count, p.y), p.x % count); }\n");
        gl.UseProgram(program);
        gl.ActiveTexture(GL_TEXTURE0);
        gl.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, out_);
        gl.Uniform1i(gl.GetUniformLocation(program, "source"), 0);
        gl.Uniform1i(gl.GetUniformLocation(program, "count"), static_cast<GLint>(n));
        DrawFullScreen(gl, program, framebuffer, width_ * n, height_, 1, [](uint32_t) {});
        gl.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
        gl.DeleteProgram(program);
        std::vector<float> texels = d.Download(flat, GL_RGBA, width_ * n, height_);
        d.DeleteFramebuffer(framebuffer);
        d.DeleteTexture(flat);
        return texels;
    }

    const gl::GLTarget* Target(core::TargetId id) const {
        const gl::GLTargetSet* set = gl::LastTargetSet(context_);
        return set != nullptr ? set->Find(id) : nullptr;
    }

    GLPath path_;
    std::shared_ptr<GLTestDevice> device_;
    gl::Context* context_ = nullptr;
    GLuint depth_ = 0, second_ = 0, normals_ = 0, out_ = 0, framebuffer_ = 0;
    DepthFormat depthFormat_ = DepthFormat::D32;
    uint32_t width_ = 0, height_ = 0, outputSamples_ = 1;
};

}  // namespace

std::unique_ptr<BackendUnderTest> MakeGLBackend(GLPath path) {
    return std::make_unique<GLBackend>(path);
}

}  // namespace hbao::testing

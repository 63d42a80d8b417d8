// Out of memory at every allocation in turn, on GL: the context's entry points come through the
// application's get-proc-address function, so a test can stand between them. Each call that
// makes storage or an object (glTexImage*, glBufferData, glGen*, glCreateShader, glCreateProgram,
// glLinkProgram) is counted, and after the k-th one glGetError reports GL_OUT_OF_MEMORY, as a
// driver does when it runs out. For each k the context must return a status from the call that met
// it, leave no GL object alive once released, raise no GL error of its own, and, with memory back,
// render exactly what a context that never failed renders. The path under test follows
// HBAO_GL_TEST_PATH (fragment forces the fragment path).
#include <gtest/gtest.h>
#include <hbao/GL.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "GLTestDevice.h"
#include "ProceduralScene.h"

namespace hbao::testing {
namespace {

// What stands between the context and the driver: process-wide, as GL entry points carry no user
// pointer.
struct Injection {
    uint64_t failAt = UINT64_MAX;
    uint64_t attempts = 0;
    bool failed = false;
    GLenum pending = GL_NO_ERROR;
    std::map<std::string, std::set<GLuint>> live;  // object kind -> names alive
    std::map<std::string, void*> real;

    void Allocated() {
        if (attempts++ == failAt) {
            failed = true;
            pending = GL_OUT_OF_MEMORY;
        }
    }
    size_t LiveObjects() const {
        size_t n = 0;
        for (const auto& [kind, names] : live)
            n += names.size();
        return n;
    }
    std::string DescribeLive() const {
        std::string s;
        for (const auto& [kind, names] : live)
            if (!names.empty()) s += kind + " x" + std::to_string(names.size()) + " ";
        return s;
    }
};
Injection& Inject() {
    static Injection injection;
    return injection;
}

template <typename F>
F Real(const char* name) {
    return reinterpret_cast<F>(Inject().real.at(name));
}

GLenum APIENTRY WrapGetError() {
    Injection& in = Inject();
    if (in.pending != GL_NO_ERROR) {
        const GLenum e = in.pending;
        in.pending = GL_NO_ERROR;
        return e;
    }
    return Real<PFNGLGETERRORPROC>("glGetError")();
}

#define HBAO_WRAP_GEN(Name, Kind)                                      \
    void APIENTRY Wrap##Name(GLsizei n, GLuint* names) {               \
        Real<void(APIENTRY*)(GLsizei, GLuint*)>("gl" #Name)(n, names); \
        for (GLsizei i = 0; i < n; ++i)                                \
            Inject().live[Kind].insert(names[i]);                      \
        Inject().Allocated();                                          \
    }
#define HBAO_WRAP_DELETE(Name, Kind)                                         \
    void APIENTRY Wrap##Name(GLsizei n, const GLuint* names) {               \
        Real<void(APIENTRY*)(GLsizei, const GLuint*)>("gl" #Name)(n, names); \
        for (GLsizei i = 0; i < n; ++i)                                      \
            Inject().live[Kind].erase(names[i]);                             \
    }
HBAO_WRAP_GEN(GenTextures, "texture")
HBAO_WRAP_DELETE(DeleteTextures, "texture")
HBAO_WRAP_GEN(GenBuffers, "buffer")
HBAO_WRAP_DELETE(DeleteBuffers, "buffer")
HBAO_WRAP_GEN(GenFramebuffers, "framebuffer")
HBAO_WRAP_DELETE(DeleteFramebuffers, "framebuffer")
HBAO_WRAP_GEN(GenVertexArrays, "vertex array")
HBAO_WRAP_DELETE(DeleteVertexArrays, "vertex array")
HBAO_WRAP_GEN(GenQueries, "query")
HBAO_WRAP_DELETE(DeleteQueries, "query")
HBAO_WRAP_GEN(GenSamplers, "sampler")
HBAO_WRAP_DELETE(DeleteSamplers, "sampler")
#undef HBAO_WRAP_GEN
#undef HBAO_WRAP_DELETE

GLuint APIENTRY WrapCreateShader(GLenum type) {
    const GLuint name = Real<PFNGLCREATESHADERPROC>("glCreateShader")(type);
    if (name != 0) Inject().live["shader"].insert(name);
    Inject().Allocated();
    return name;
}
void APIENTRY WrapDeleteShader(GLuint name) {
    Real<PFNGLDELETESHADERPROC>("glDeleteShader")(name);
    Inject().live["shader"].erase(name);
}
GLuint APIENTRY WrapCreateProgram() {
    const GLuint name = Real<PFNGLCREATEPROGRAMPROC>("glCreateProgram")();
    if (name != 0) Inject().live["program"].insert(name);
    Inject().Allocated();
    return name;
}
void APIENTRY WrapDeleteProgram(GLuint name) {
    Real<PFNGLDELETEPROGRAMPROC>("glDeleteProgram")(name);
    Inject().live["program"].erase(name);
}
void APIENTRY WrapLinkProgram(GLuint program) {
    Real<PFNGLLINKPROGRAMPROC>("glLinkProgram")(program);
    Inject().Allocated();
}
void APIENTRY WrapTexImage2D(GLenum target, GLint level, GLint internalFormat, GLsizei width,
                             GLsizei height, GLint border, GLenum format, GLenum type,
                             const void* pixels) {
    Real<PFNGLTEXIMAGE2DPROC>("glTexImage2D")(target, level, internalFormat, width, height, border,
                                              format, type, pixels);
    Inject().Allocated();
}
void APIENTRY WrapTexImage3D(GLenum target, GLint level, GLint internalFormat, GLsizei width,
                             GLsizei height, GLsizei depth, GLint border, GLenum format,
                             GLenum type, const void* pixels) {
    Real<PFNGLTEXIMAGE3DPROC>("glTexImage3D")(target, level, internalFormat, width, height, depth,
                                              border, format, type, pixels);
    Inject().Allocated();
}
void APIENTRY WrapBufferData(GLenum target, GLsizeiptr size, const void* data, GLenum usage) {
    Real<PFNGLBUFFERDATAPROC>("glBufferData")(target, size, data, usage);
    Inject().Allocated();
}

void* GetProcAddressWithInjection(const char* name, void*) {
    static const std::map<std::string, void*> wrapped = {
        {"glGetError", reinterpret_cast<void*>(&WrapGetError)},
        {"glGenTextures", reinterpret_cast<void*>(&WrapGenTextures)},
        {"glDeleteTextures", reinterpret_cast<void*>(&WrapDeleteTextures)},
        {"glGenBuffers", reinterpret_cast<void*>(&WrapGenBuffers)},
        {"glDeleteBuffers", reinterpret_cast<void*>(&WrapDeleteBuffers)},
        {"glGenFramebuffers", reinterpret_cast<void*>(&WrapGenFramebuffers)},
        {"glDeleteFramebuffers", reinterpret_cast<void*>(&WrapDeleteFramebuffers)},
        {"glGenVertexArrays", reinterpret_cast<void*>(&WrapGenVertexArrays)},
        {"glDeleteVertexArrays", reinterpret_cast<void*>(&WrapDeleteVertexArrays)},
        {"glGenQueries", reinterpret_cast<void*>(&WrapGenQueries)},
        {"glDeleteQueries", reinterpret_cast<void*>(&WrapDeleteQueries)},
        {"glGenSamplers", reinterpret_cast<void*>(&WrapGenSamplers)},
        {"glDeleteSamplers", reinterpret_cast<void*>(&WrapDeleteSamplers)},
        {"glCreateShader", reinterpret_cast<void*>(&WrapCreateShader)},
        {"glDeleteShader", reinterpret_cast<void*>(&WrapDeleteShader)},
        {"glCreateProgram", reinterpret_cast<void*>(&WrapCreateProgram)},
        {"glDeleteProgram", reinterpret_cast<void*>(&WrapDeleteProgram)},
        {"glLinkProgram", reinterpret_cast<void*>(&WrapLinkProgram)},
        {"glTexImage2D", reinterpret_cast<void*>(&WrapTexImage2D)},
        {"glTexImage3D", reinterpret_cast<void*>(&WrapTexImage3D)},
        {"glBufferData", reinterpret_cast<void*>(&WrapBufferData)},
    };
    void* real = GLTestDevice::GetProcAddress(name, nullptr);
    const auto w = wrapped.find(name);
    if (w == wrapped.end() || real == nullptr) return real;
    Inject().real[name] = real;
    return w->second;
}

struct Frame {
    GLuint depth = 0, out = 0, framebuffer = 0;
    gl::InputData input;
    gl::OutputData output;
    uint32_t width = 0, height = 0;
};

Frame MakeFrame(GLTestDevice& d, uint32_t w, uint32_t h) {
    Frame f;
    f.width = w;
    f.height = h;
    const scenes::Camera camera =
        scenes::LookAt(scenes::Convention::GL, {-2, 3, -6}, {0, 1, 4}, 60, double(w) / h, 0.1, 100);
    const scenes::RenderedScene scene = scenes::Render(scenes::Courtyard(), camera, {w, h});
    f.depth = d.CreateTexture2D(GL_DEPTH_COMPONENT32F, w, h, scene.hardwareDepth.texels.data(), 1);
    f.out = d.CreateTexture2D(GL_RGBA32F, w, h);
    f.framebuffer = d.CreateFramebuffer(f.out);
    f.input.depth.projection = scenes::ToProjection(camera);
    f.input.depthTexture = {GL_TEXTURE_2D, f.depth, {w, h, 1}};
    f.output.target.framebuffer = f.framebuffer;
    f.output.target.info = {w, h, 1};
    return f;
}

void ClearOutput(GLTestDevice& d, const Frame& f) {
    const float clear[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    GLint previous = 0;
    d.gl().GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
    d.gl().BindFramebuffer(GL_DRAW_FRAMEBUFFER, f.framebuffer);
    d.gl().ClearBufferfv(GL_COLOR, 0, clear);
    d.gl().BindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(previous));
}

Parameters SecondParameters() {
    Parameters p;
    p.stepCount = StepCount::Eight;
    p.blur.radius = BlurRadius::Two;
    p.radius = 2.0f;
    return p;
}

TEST(GLAllocationFailure, EveryAllocationFailingInTurnIsAStatusAndLeavesNothing) {
    GLTestDevice d;
    ASSERT_TRUE(d.ok()) << d.error();
    Frame a = MakeFrame(d, 64, 48), b = MakeFrame(d, 40, 24);
    gl::ContextCreateInfo info;
    info.getProcAddress = &GetProcAddressWithInjection;
    info.enableTimestamps = true;
    const char* path = std::getenv("HBAO_GL_TEST_PATH");
    info.forceFragmentPath = path != nullptr && std::strcmp(path, "fragment") == 0;
    Injection& in = Inject();
    auto renderBoth = [&](gl::Context* context, Result* ra, Result* rb) {
        ClearOutput(d, a);
        ClearOutput(d, b);
        *ra = context->RenderAO(a.input, Parameters{}, a.output);
        *rb = context->RenderAO(b.input, SecondParameters(), b.output);
        d.Finish();
    };

    std::vector<float> expectedA, expectedB;
    {
        gl::Context* context = nullptr;
        Result r = gl::CreateContext(info, &context);
        ASSERT_TRUE(r.Ok()) << r.detail;
        Result ra, rb;
        renderBoth(context, &ra, &rb);
        ASSERT_TRUE(ra.Ok() && rb.Ok()) << ra.detail << rb.detail;
        expectedA = d.Download(a.out, GL_RGBA, a.width, a.height);
        expectedB = d.Download(b.out, GL_RGBA, b.width, b.height);
        context->Release();
        EXPECT_EQ(in.LiveObjects(), 0u) << in.DescribeLive();
    }
    const uint64_t allocations = in.attempts;
    std::printf("  %s path: creating the context and its first two frames made %llu allocations\n",
                info.forceFragmentPath ? "fragment" : "compute", (unsigned long long)allocations);
    ASSERT_GT(allocations, 0u);

    uint64_t failedCreate = 0, failedRender = 0;
    for (uint64_t k = 0; k < allocations; ++k) {
        in.attempts = 0;
        in.failed = false;
        in.pending = GL_NO_ERROR;
        in.failAt = k;
        gl::Context* context = nullptr;
        Result r = gl::CreateContext(info, &context);
        if (!r.Ok()) {
            ++failedCreate;
            EXPECT_EQ(context, nullptr) << "allocation " << k;
            EXPECT_EQ(in.LiveObjects(), 0u) << "allocation " << k << ": a failed CreateContext ("
                                            << r.detail << ") left " << in.DescribeLive();
            ASSERT_TRUE(d.messages().empty()) << "allocation " << k << ": " << d.messages().front();
            continue;
        }
        Result ra, rb;
        renderBoth(context, &ra, &rb);
        const bool noticed = !ra.Ok() || !rb.Ok();
        if (noticed) {
            ++failedRender;
            const Result& failure = !ra.Ok() ? ra : rb;
            EXPECT_TRUE(failure.status == Status::GLCallFailed ||
                        failure.status == Status::MemoryAllocationFailed ||
                        failure.status == Status::GLResourceCreationFailed)
                << "allocation " << k << ": " << StatusName(failure.status) << ": "
                << failure.detail;
        }
        in.pending = GL_NO_ERROR;
        in.failAt = UINT64_MAX;
        renderBoth(context, &ra, &rb);
        EXPECT_TRUE(ra.Ok() && rb.Ok())
            << "allocation " << k << ", memory back: " << ra.detail << rb.detail;
        EXPECT_EQ(d.Download(a.out, GL_RGBA, a.width, a.height), expectedA)
            << "allocation " << k << ", memory back";
        EXPECT_EQ(d.Download(b.out, GL_RGBA, b.width, b.height), expectedB)
            << "allocation " << k << ", memory back";
        context->Release();
        EXPECT_EQ(in.LiveObjects(), 0u)
            << "allocation " << k << ": left after Release: " << in.DescribeLive();
        ASSERT_TRUE(d.messages().empty()) << "allocation " << k << ": " << d.messages().front();
    }
    std::printf("  %llu allocations failed in turn: CreateContext refused %llu, RenderAO %llu\n",
                (unsigned long long)allocations, (unsigned long long)failedCreate,
                (unsigned long long)failedRender);
    EXPECT_EQ(failedCreate + failedRender, allocations)
        << "every injected failure must surface as a status";
    for (const Frame* f : {&a, &b}) {
        d.DeleteFramebuffer(f->framebuffer);
        d.DeleteTexture(f->depth);
        d.DeleteTexture(f->out);
    }
    EXPECT_TRUE(d.messages().empty());
}

}  // namespace
}  // namespace hbao::testing

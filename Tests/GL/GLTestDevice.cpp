#include "GLTestDevice.h"

// No X11 headers through eglplatform.h: Xlib's macros (Status, None, Bool) clash with ours.
#define EGL_NO_X11
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace hbao::testing {
namespace {

// Every member of GLFunctions, loaded by name; the static_assert below keeps the two in step.
// clang-format off
#define HBAO_GL_TEST_FUNCTIONS(X) \
    X(GetError) \
    X(GetIntegerv) \
    X(GetBooleanv) \
    X(GetFloatv) \
    X(GetString) \
    X(GetStringi) \
    X(Enable) \
    X(Disable) \
    X(IsEnabled) \
    X(PixelStorei) \
    X(GenTextures) \
    X(DeleteTextures) \
    X(BindTexture) \
    X(ActiveTexture) \
    X(TexStorage2D) \
    X(TexStorage2DMultisample) \
    X(TexSubImage2D) \
    X(TexParameteri) \
    X(GetTexImage) \
    X(GetTexLevelParameteriv) \
    X(GenFramebuffers) \
    X(DeleteFramebuffers) \
    X(BindFramebuffer) \
    X(FramebufferTexture) \
    X(FramebufferTexture2D) \
    X(CheckFramebufferStatus) \
    X(BlitFramebuffer) \
    X(Viewport) \
    X(ClearColor) \
    X(Clear) \
    X(CreateShader) \
    X(ShaderSource) \
    X(CompileShader) \
    X(GetShaderiv) \
    X(GetShaderInfoLog) \
    X(CreateProgram) \
    X(AttachShader) \
    X(LinkProgram) \
    X(GetProgramiv) \
    X(GetProgramInfoLog) \
    X(UseProgram) \
    X(DeleteShader) \
    X(DeleteProgram) \
    X(DispatchCompute) \
    X(MemoryBarrier) \
    X(BindImageTexture) \
    X(GenBuffers) \
    X(BindBuffer) \
    X(BufferData) \
    X(BindBufferBase) \
    X(BindBufferRange) \
    X(BlendColor) \
    X(GenSamplers) \
    X(DeleteSamplers) \
    X(BindSampler) \
    X(SampleMaski) \
    X(DrawArrays) \
    X(GetUniformLocation) \
    X(Uniform1i) \
    X(GetIntegeri_v) \
    X(DeleteBuffers) \
    X(DebugMessageCallback) \
    X(DebugMessageControl) \
    X(DebugMessageInsert) \
    X(Finish) \
    X(BlendFunc) \
    X(BlendEquation) \
    X(GenVertexArrays) \
    X(DeleteVertexArrays) \
    X(BindVertexArray) \
    X(VertexAttribPointer) \
    X(EnableVertexAttribArray) \
    X(DrawElements) \
    X(DrawBuffer) \
    X(DrawBuffers) \
    X(ReadBuffer) \
    X(ClearBufferfv) \
    X(CopyImageSubData) \
    X(ClipControl) \
    X(DepthFunc) \
    X(DepthMask) \
    X(DepthRangef) \
    X(ColorMask) \
    X(FrontFace) \
    X(PolygonMode) \
    X(UniformMatrix4fv) \
    X(Uniform4fv) \
    X(GetFramebufferAttachmentParameteriv)
// clang-format on

#define HBAO_COUNT_ONE(name) +1
constexpr size_t kFunctionCount = 0 HBAO_GL_TEST_FUNCTIONS(HBAO_COUNT_ONE);
#undef HBAO_COUNT_ONE
static_assert(sizeof(GLFunctions) == kFunctionCount * sizeof(void (*)()),
              "every member of GLFunctions must be listed in HBAO_GL_TEST_FUNCTIONS");

std::string Hex(unsigned value) {
    char text[16];
    std::snprintf(text, sizeof(text), "0x%04X", value);
    return text;
}

const char* EglErrorName(EGLint error) {
    switch (error) {
        case EGL_SUCCESS:
            return "EGL_SUCCESS";
        case EGL_NOT_INITIALIZED:
            return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ACCESS:
            return "EGL_BAD_ACCESS";
        case EGL_BAD_ALLOC:
            return "EGL_BAD_ALLOC";
        case EGL_BAD_ATTRIBUTE:
            return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_CONFIG:
            return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT:
            return "EGL_BAD_CONTEXT";
        case EGL_BAD_CURRENT_SURFACE:
            return "EGL_BAD_CURRENT_SURFACE";
        case EGL_BAD_DISPLAY:
            return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH:
            return "EGL_BAD_MATCH";
        case EGL_BAD_NATIVE_PIXMAP:
            return "EGL_BAD_NATIVE_PIXMAP";
        case EGL_BAD_NATIVE_WINDOW:
            return "EGL_BAD_NATIVE_WINDOW";
        case EGL_BAD_PARAMETER:
            return "EGL_BAD_PARAMETER";
        case EGL_BAD_SURFACE:
            return "EGL_BAD_SURFACE";
        case EGL_CONTEXT_LOST:
            return "EGL_CONTEXT_LOST";
        default:
            return "unknown EGL error";
    }
}

// "<call> failed: EGL error 0x3009 (EGL_BAD_MATCH)", with the error eglGetError returns now.
std::string EglFailure(const std::string& call) {
    const EGLint error = eglGetError();
    return call + " failed: EGL error " + Hex(static_cast<unsigned>(error)) + " (" +
           EglErrorName(error) + ")";
}

// Whether the space-separated extension string names `extension` exactly.
bool HasExtension(const char* extensions, const char* extension) {
    if (!extensions) return false;
    const size_t length = std::strlen(extension);
    for (const char* p = extensions; (p = std::strstr(p, extension)) != nullptr; p += length) {
        const bool starts = p == extensions || p[-1] == ' ';
        const bool ends = p[length] == ' ' || p[length] == '\0';
        if (starts && ends) return true;
    }
    return false;
}

const char* SourceName(GLenum source) {
    switch (source) {
        case GL_DEBUG_SOURCE_API:
            return "API";
        case GL_DEBUG_SOURCE_WINDOW_SYSTEM:
            return "WINDOW_SYSTEM";
        case GL_DEBUG_SOURCE_SHADER_COMPILER:
            return "SHADER_COMPILER";
        case GL_DEBUG_SOURCE_THIRD_PARTY:
            return "THIRD_PARTY";
        case GL_DEBUG_SOURCE_APPLICATION:
            return "APPLICATION";
        default:
            return "OTHER";
    }
}

const char* TypeName(GLenum type) {
    switch (type) {
        case GL_DEBUG_TYPE_ERROR:
            return "ERROR";
        case GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR:
            return "DEPRECATED_BEHAVIOR";
        case GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR:
            return "UNDEFINED_BEHAVIOR";
        case GL_DEBUG_TYPE_PORTABILITY:
            return "PORTABILITY";
        case GL_DEBUG_TYPE_PERFORMANCE:
            return "PERFORMANCE";
        case GL_DEBUG_TYPE_MARKER:
            return "MARKER";
        case GL_DEBUG_TYPE_PUSH_GROUP:
            return "PUSH_GROUP";
        case GL_DEBUG_TYPE_POP_GROUP:
            return "POP_GROUP";
        default:
            return "OTHER";
    }
}

const char* SeverityName(GLenum severity) {
    switch (severity) {
        case GL_DEBUG_SEVERITY_HIGH:
            return "HIGH";
        case GL_DEBUG_SEVERITY_MEDIUM:
            return "MEDIUM";
        case GL_DEBUG_SEVERITY_LOW:
            return "LOW";
        default:
            return "NOTIFICATION";
    }
}

bool IsDepthFormat(GLenum internalFormat) {
    return internalFormat == GL_DEPTH_COMPONENT16 || internalFormat == GL_DEPTH_COMPONENT24 ||
           internalFormat == GL_DEPTH_COMPONENT32 || internalFormat == GL_DEPTH_COMPONENT32F;
}

// Sets the pack or unpack state to tightly packed rows from client memory, restores it after.
class PixelStoreScope {
public:
    PixelStoreScope(const GLFunctions& gl, bool pack) : gl_(gl), pack_(pack) {
        gl_.GetIntegerv(pack ? GL_PIXEL_PACK_BUFFER_BINDING : GL_PIXEL_UNPACK_BUFFER_BINDING,
                        &buffer_);
        gl_.BindBuffer(pack ? GL_PIXEL_PACK_BUFFER : GL_PIXEL_UNPACK_BUFFER, 0);
        const GLenum* names = pack ? kPack : kUnpack;
        for (int i = 0; i < kCount; ++i) {
            gl_.GetIntegerv(names[i], &saved_[i]);
            gl_.PixelStorei(names[i], names[i] == names[0] ? 4 : 0);
        }
    }
    ~PixelStoreScope() {
        const GLenum* names = pack_ ? kPack : kUnpack;
        for (int i = 0; i < kCount; ++i)
            gl_.PixelStorei(names[i], saved_[i]);
        gl_.BindBuffer(pack_ ? GL_PIXEL_PACK_BUFFER : GL_PIXEL_UNPACK_BUFFER,
                       static_cast<GLuint>(buffer_));
    }
    PixelStoreScope(const PixelStoreScope&) = delete;
    PixelStoreScope& operator=(const PixelStoreScope&) = delete;

private:
    // Alignment first (set to 4, every float row is a multiple of it), then those set to 0.
    static constexpr int kCount = 5;
    static constexpr GLenum kPack[kCount] = {GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH,
                                             GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS,
                                             GL_PACK_SWAP_BYTES};
    static constexpr GLenum kUnpack[kCount] = {GL_UNPACK_ALIGNMENT, GL_UNPACK_ROW_LENGTH,
                                               GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS,
                                               GL_UNPACK_SWAP_BYTES};
    const GLFunctions& gl_;
    bool pack_;
    GLint buffer_ = 0;
    GLint saved_[kCount] = {};
};

}  // namespace

bool LoadGLFunctions(void* (*getProcAddress)(const char* name, void* user), void* user,
                     GLFunctions* out, std::string* missing) {
    std::string notFound;
#define HBAO_LOAD(name)                                                                  \
    out->name = reinterpret_cast<decltype(out->name)>(getProcAddress("gl" #name, user)); \
    if (!out->name) notFound += std::string(notFound.empty() ? "" : ", ") + "gl" #name;
    HBAO_GL_TEST_FUNCTIONS(HBAO_LOAD)
#undef HBAO_LOAD
    if (missing) *missing = notFound;
    return notFound.empty();
}

void* GLTestDevice::GetProcAddress(const char* name, void*) {
    return reinterpret_cast<void*>(eglGetProcAddress(name));
}

void APIENTRY GLTestDevice::OnMessage(GLenum source, GLenum type, GLuint id, GLenum severity,
                                      GLsizei length, const GLchar* message, const void* user) {
    const bool recorded = severity == GL_DEBUG_SEVERITY_HIGH ||
                          severity == GL_DEBUG_SEVERITY_MEDIUM || type == GL_DEBUG_TYPE_ERROR ||
                          type == GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR ||
                          type == GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR;
    if (!recorded) return;
    const std::string text = length < 0 ? std::string(message) : std::string(message, length);
    auto* device = const_cast<GLTestDevice*>(static_cast<const GLTestDevice*>(user));
    device->messages_.push_back(std::string("GL debug message: source ") + SourceName(source) +
                                ", type " + TypeName(type) + ", id " + std::to_string(id) +
                                ", severity " + SeverityName(severity) + ": " + text);
}

namespace {

// The first EGL device's display (EGL_EXT_platform_device), for drivers without Mesa's surfaceless
// platform: NVIDIA's EGL on a headless datacentre GPU is one.
EGLDisplay DeviceDisplay(PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplay, std::string* error) {
    auto queryDevices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    if (!queryDevices) {
        *error = "eglGetProcAddress found no eglQueryDevicesEXT (EGL_EXT_device_enumeration)";
        return EGL_NO_DISPLAY;
    }
    EGLDeviceEXT device = nullptr;
    EGLint count = 0;
    if (!queryDevices(1, &device, &count) || count < 1) {
        *error =
            count < 1 ? "eglQueryDevicesEXT found no EGL device" : EglFailure("eglQueryDevicesEXT");
        return EGL_NO_DISPLAY;
    }
    EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
    if (display == EGL_NO_DISPLAY)
        *error = EglFailure("eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT)");
    return display;
}

}  // namespace

GLTestDevice::GLTestDevice(int major, int minor) {
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    // HBAO_GL_TEST_EGL_PLATFORM=device takes the device platform even where Mesa's is there, so
    // the NVIDIA way can be tried here too.
    const char* forced = std::getenv("HBAO_GL_TEST_EGL_PLATFORM");
    const bool surfaceless = HasExtension(clientExtensions, "EGL_MESA_platform_surfaceless") &&
                             !(forced != nullptr && std::string(forced) == "device");
    if (!surfaceless && !HasExtension(clientExtensions, "EGL_EXT_platform_device")) {
        error_ =
            "EGL has neither EGL_MESA_platform_surfaceless (Debian: libegl-mesa0) nor "
            "EGL_EXT_platform_device";
        return;
    }
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay) {
        error_ = "eglGetProcAddress found no eglGetPlatformDisplayEXT (EGL_EXT_platform_base)";
        return;
    }
    EGLDisplay display = EGL_NO_DISPLAY;
    if (surfaceless) {
        display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (display == EGL_NO_DISPLAY)
            error_ = EglFailure("eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA)");
    } else {
        display = DeviceDisplay(getPlatformDisplay, &error_);
    }
    if (display == EGL_NO_DISPLAY) return;
    display_ = display;
    EGLint eglMajor = 0, eglMinor = 0;
    if (!eglInitialize(display, &eglMajor, &eglMinor)) {
        error_ = EglFailure("eglInitialize");
        return;
    }
    initialized_ = true;
    const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
    for (const char* needed : {"EGL_KHR_create_context", "EGL_KHR_surfaceless_context"}) {
        if (!HasExtension(extensions, needed)) {
            error_ = std::string("the EGL display has no ") + needed;
            return;
        }
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        error_ = EglFailure("eglBindAPI(EGL_OPENGL_API)");
        return;
    }
    // The core profile exists from 3.2; earlier versions are asked for without a profile.
    std::vector<EGLint> attributes = {EGL_CONTEXT_MAJOR_VERSION, major,
                                      EGL_CONTEXT_MINOR_VERSION, minor,
                                      EGL_CONTEXT_OPENGL_DEBUG,  EGL_TRUE};
    if (major * 10 + minor >= 32) {
        attributes.push_back(EGL_CONTEXT_OPENGL_PROFILE_MASK);
        attributes.push_back(EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT);
    }
    attributes.push_back(EGL_NONE);
    // Without EGL_KHR_no_config_context any OpenGL-renderable config will do: nothing is drawn to
    // a surface of it.
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!HasExtension(extensions, "EGL_KHR_no_config_context")) {
        const EGLint wanted[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLint configs = 0;
        if (!eglChooseConfig(display, wanted, &config, 1, &configs) || configs < 1) {
            error_ = configs < 1 ? "the EGL display has no OpenGL config and no "
                                   "EGL_KHR_no_config_context"
                                 : EglFailure("eglChooseConfig(EGL_OPENGL_BIT)");
            return;
        }
    }
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, attributes.data());
    if (context == EGL_NO_CONTEXT) {
        error_ = EglFailure("eglCreateContext(OpenGL " + std::to_string(major) + "." +
                            std::to_string(minor) + " core, debug)");
        return;
    }
    context_ = context;
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        error_ = EglFailure("eglMakeCurrent(no surface)");
        return;
    }

    std::string missing;
    if (!LoadGLFunctions(&GLTestDevice::GetProcAddress, nullptr, &gl_, &missing)) {
        error_ = "eglGetProcAddress found no " + missing;
        return;
    }

    gl_.GetIntegerv(GL_MAJOR_VERSION, &major_);
    gl_.GetIntegerv(GL_MINOR_VERSION, &minor_);
    const GLubyte* renderer = gl_.GetString(GL_RENDERER);
    renderer_ = renderer ? reinterpret_cast<const char*>(renderer) : "";
    if (!CheckError("glGetIntegerv(GL_MAJOR_VERSION)")) {
        error_ = messages_.back();
        return;
    }

    // KHR_debug: core from 4.3, an extension before.
    bool khrDebug = major_ * 10 + minor_ >= 43;
    GLint extensionCount = 0;
    gl_.GetIntegerv(GL_NUM_EXTENSIONS, &extensionCount);
    for (GLint i = 0; i < extensionCount && !khrDebug; ++i) {
        const GLubyte* name = gl_.GetStringi(GL_EXTENSIONS, static_cast<GLuint>(i));
        khrDebug = name && std::strcmp(reinterpret_cast<const char*>(name), "GL_KHR_debug") == 0;
    }
    if (!khrDebug) {
        error_ = "the context (" + renderer_ + ") has neither GL 4.3 nor GL_KHR_debug";
        return;
    }
    gl_.Enable(GL_DEBUG_OUTPUT);
    gl_.Enable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    // Everything is delivered (low severity is off by default); OnMessage picks what to record.
    gl_.DebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
    gl_.DebugMessageCallback(OnMessage, this);
    if (!CheckError("glDebugMessageCallback")) {
        error_ = messages_.back();
        return;
    }
}

GLTestDevice::~GLTestDevice() {
    if (context_ && gl_.DebugMessageCallback && ok()) gl_.DebugMessageCallback(nullptr, nullptr);
    if (context_) {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
    }
    if (initialized_) eglTerminate(display_);
    eglReleaseThread();
}

bool GLTestDevice::CheckError(const char* call) {
    bool clean = true;
    // GL keeps one flag per kind of error; a handful of reads clears them all.
    for (int i = 0; i < 8; ++i) {
        const GLenum error = gl_.GetError();
        if (error == GL_NO_ERROR) break;
        messages_.push_back("GL error " + Hex(error) + " after " + call);
        clean = false;
    }
    return clean;
}

GLuint GLTestDevice::CreateTexture2D(GLenum internalFormat, uint32_t width, uint32_t height,
                                     const float* rgbaOrRed, int channels) {
    if (!ok()) return 0;
    const bool depth = IsDepthFormat(internalFormat);
    GLenum format = GL_DEPTH_COMPONENT;
    if (!depth) {
        format = channels == 1 ? GL_RED : channels == 2 ? GL_RG : channels == 4 ? GL_RGBA : 0;
    }
    if (rgbaOrRed && format == 0) {
        messages_.push_back("CreateTexture2D: channels must be 1, 2 or 4, not " +
                            std::to_string(channels));
        return 0;
    }
    GLint previous = 0;
    gl_.GetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
    GLuint texture = 0;
    gl_.GenTextures(1, &texture);
    gl_.BindTexture(GL_TEXTURE_2D, texture);
    gl_.TexStorage2D(GL_TEXTURE_2D, 1, internalFormat, static_cast<GLsizei>(width),
                     static_cast<GLsizei>(height));
    bool created = CheckError("glTexStorage2D");
    if (created && rgbaOrRed) {
        PixelStoreScope unpack(gl_, false);
        gl_.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, static_cast<GLsizei>(width),
                          static_cast<GLsizei>(height), format, GL_FLOAT, rgbaOrRed);
        created = CheckError("glTexSubImage2D");
    }
    if (created) {
        gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        created = CheckError("glTexParameteri");
    }
    gl_.BindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous));
    if (!created) {
        gl_.DeleteTextures(1, &texture);
        return 0;
    }
    return texture;
}

GLuint GLTestDevice::CreateTexture2DMultisample(GLenum internalFormat, uint32_t width,
                                                uint32_t height, uint32_t samples) {
    if (!ok()) return 0;
    GLint previous = 0;
    gl_.GetIntegerv(GL_TEXTURE_BINDING_2D_MULTISAMPLE, &previous);
    GLuint texture = 0;
    gl_.GenTextures(1, &texture);
    gl_.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, texture);
    gl_.TexStorage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, static_cast<GLsizei>(samples),
                                internalFormat, static_cast<GLsizei>(width),
                                static_cast<GLsizei>(height), GL_TRUE);
    const bool created = CheckError("glTexStorage2DMultisample");
    gl_.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, static_cast<GLuint>(previous));
    if (!created) {
        gl_.DeleteTextures(1, &texture);
        return 0;
    }
    return texture;
}

std::vector<float> GLTestDevice::Download(GLuint texture, GLenum format, uint32_t width,
                                          uint32_t height) {
    if (!ok()) return {};
    const size_t channels = format == GL_RED || format == GL_DEPTH_COMPONENT ? 1
                            : format == GL_RG                                ? 2
                            : format == GL_RGBA                              ? 4
                                                                             : 0;
    if (channels == 0) {
        messages_.push_back("Download: format " + Hex(format) +
                            " is none of GL_RED, GL_RG, GL_RGBA, GL_DEPTH_COMPONENT");
        return {};
    }
    // Shader image stores and other incoherent writes become visible to the read below.
    if (major_ * 10 + minor_ >= 42) {
        gl_.MemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT | GL_PIXEL_BUFFER_BARRIER_BIT);
    }
    GLint previous = 0;
    gl_.GetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
    gl_.BindTexture(GL_TEXTURE_2D, texture);
    std::vector<float> texels;
    // glGetTexImage writes the whole level: the size asked for must be the texture's.
    GLint levelWidth = 0, levelHeight = 0;
    gl_.GetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &levelWidth);
    gl_.GetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &levelHeight);
    const bool queried = CheckError("glGetTexLevelParameteriv");
    if (queried && (static_cast<uint32_t>(levelWidth) != width ||
                    static_cast<uint32_t>(levelHeight) != height)) {
        messages_.push_back("Download: texture " + std::to_string(texture) + " is " +
                            std::to_string(levelWidth) + "x" + std::to_string(levelHeight) +
                            ", not " + std::to_string(width) + "x" + std::to_string(height));
    } else if (queried) {
        texels.assign(size_t{width} * height * channels, std::numeric_limits<float>::quiet_NaN());
        PixelStoreScope pack(gl_, true);
        gl_.GetTexImage(GL_TEXTURE_2D, 0, format, GL_FLOAT, texels.data());
        if (!CheckError("glGetTexImage")) texels.clear();
    }
    gl_.BindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous));
    return texels;
}

GLuint GLTestDevice::CreateFramebuffer(GLuint colourTexture) {
    if (!ok()) return 0;
    GLint previousDraw = 0, previousRead = 0;
    gl_.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previousDraw);
    gl_.GetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previousRead);
    GLuint framebuffer = 0;
    gl_.GenFramebuffers(1, &framebuffer);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    // glFramebufferTexture takes 2D and 2D multisample textures alike.
    gl_.FramebufferTexture(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, colourTexture, 0);
    bool complete = CheckError("glFramebufferTexture");
    if (complete) {
        const GLenum status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
        complete = CheckError("glCheckFramebufferStatus") && status == GL_FRAMEBUFFER_COMPLETE;
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            messages_.push_back("CreateFramebuffer: glCheckFramebufferStatus returned " +
                                Hex(status) + " for texture " + std::to_string(colourTexture));
        }
    }
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(previousDraw));
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previousRead));
    if (!complete) {
        gl_.DeleteFramebuffers(1, &framebuffer);
        return 0;
    }
    return framebuffer;
}

void GLTestDevice::DeleteTexture(GLuint texture) {
    if (!ok() || texture == 0) return;
    gl_.DeleteTextures(1, &texture);
    CheckError("glDeleteTextures");
}

void GLTestDevice::DeleteFramebuffer(GLuint framebuffer) {
    if (!ok() || framebuffer == 0) return;
    gl_.DeleteFramebuffers(1, &framebuffer);
    CheckError("glDeleteFramebuffers");
}

void GLTestDevice::Finish() {
    if (!ok()) return;
    gl_.Finish();
    CheckError("glFinish");
}

}  // namespace hbao::testing

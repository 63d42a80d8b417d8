// A headless OpenGL device for the GL backend's tests: a core-profile debug context on EGL's
// surfaceless platform (Mesa llvmpipe here, or whatever GPU Mesa finds), or on the first EGL device
// where the driver has no surfaceless platform (NVIDIA); no surface.
// Every GL entry point comes through eglGetProcAddress; no libGL or libOpenGL is linked. KHR_debug
// is on and synchronous: every message of high or medium severity, and every error, deprecated-
// or undefined-behaviour message, is recorded and fails the test. The helpers check glGetError
// after their calls and record an error there too.
//
// One device at a time per process: the context is made current on the constructing thread and
// the destructor terminates the EGL display, which every device on the platform shares.
#pragma once

#include <GL/glcorearb.h>

#include <cstdint>
#include <string>
#include <vector>

namespace hbao::testing {

// The GL entry points the device and its tests use, named like the GL functions without "gl".
// Every member is a function pointer: LoadGLFunctions (GLTestDevice.cpp) loads each by its name.
struct GLFunctions {
    PFNGLGETERRORPROC GetError = nullptr;
    PFNGLGETINTEGERVPROC GetIntegerv = nullptr;
    PFNGLGETBOOLEANVPROC GetBooleanv = nullptr;
    PFNGLGETFLOATVPROC GetFloatv = nullptr;
    PFNGLGETSTRINGPROC GetString = nullptr;
    PFNGLGETSTRINGIPROC GetStringi = nullptr;
    PFNGLENABLEPROC Enable = nullptr;
    PFNGLDISABLEPROC Disable = nullptr;
    PFNGLISENABLEDPROC IsEnabled = nullptr;
    PFNGLPIXELSTOREIPROC PixelStorei = nullptr;
    PFNGLGENTEXTURESPROC GenTextures = nullptr;
    PFNGLDELETETEXTURESPROC DeleteTextures = nullptr;
    PFNGLBINDTEXTUREPROC BindTexture = nullptr;
    PFNGLACTIVETEXTUREPROC ActiveTexture = nullptr;
    PFNGLTEXSTORAGE2DPROC TexStorage2D = nullptr;
    PFNGLTEXSTORAGE2DMULTISAMPLEPROC TexStorage2DMultisample = nullptr;
    PFNGLTEXSUBIMAGE2DPROC TexSubImage2D = nullptr;
    PFNGLTEXPARAMETERIPROC TexParameteri = nullptr;
    PFNGLGETTEXIMAGEPROC GetTexImage = nullptr;
    PFNGLGETTEXLEVELPARAMETERIVPROC GetTexLevelParameteriv = nullptr;
    PFNGLGENFRAMEBUFFERSPROC GenFramebuffers = nullptr;
    PFNGLDELETEFRAMEBUFFERSPROC DeleteFramebuffers = nullptr;
    PFNGLBINDFRAMEBUFFERPROC BindFramebuffer = nullptr;
    PFNGLFRAMEBUFFERTEXTUREPROC FramebufferTexture = nullptr;
    PFNGLFRAMEBUFFERTEXTURE2DPROC FramebufferTexture2D = nullptr;
    PFNGLCHECKFRAMEBUFFERSTATUSPROC CheckFramebufferStatus = nullptr;
    PFNGLBLITFRAMEBUFFERPROC BlitFramebuffer = nullptr;
    PFNGLVIEWPORTPROC Viewport = nullptr;
    PFNGLCLEARCOLORPROC ClearColor = nullptr;
    PFNGLCLEARPROC Clear = nullptr;
    PFNGLCREATESHADERPROC CreateShader = nullptr;
    PFNGLSHADERSOURCEPROC ShaderSource = nullptr;
    PFNGLCOMPILESHADERPROC CompileShader = nullptr;
    PFNGLGETSHADERIVPROC GetShaderiv = nullptr;
    PFNGLGETSHADERINFOLOGPROC GetShaderInfoLog = nullptr;
    PFNGLCREATEPROGRAMPROC CreateProgram = nullptr;
    PFNGLATTACHSHADERPROC AttachShader = nullptr;
    PFNGLLINKPROGRAMPROC LinkProgram = nullptr;
    PFNGLGETPROGRAMIVPROC GetProgramiv = nullptr;
    PFNGLGETPROGRAMINFOLOGPROC GetProgramInfoLog = nullptr;
    PFNGLUSEPROGRAMPROC UseProgram = nullptr;
    PFNGLDELETESHADERPROC DeleteShader = nullptr;
    PFNGLDELETEPROGRAMPROC DeleteProgram = nullptr;
    PFNGLDISPATCHCOMPUTEPROC DispatchCompute = nullptr;
    PFNGLMEMORYBARRIERPROC MemoryBarrier = nullptr;
    PFNGLBINDIMAGETEXTUREPROC BindImageTexture = nullptr;
    PFNGLGENBUFFERSPROC GenBuffers = nullptr;
    PFNGLBINDBUFFERPROC BindBuffer = nullptr;
    PFNGLBUFFERDATAPROC BufferData = nullptr;
    PFNGLBINDBUFFERBASEPROC BindBufferBase = nullptr;
    PFNGLBINDBUFFERRANGEPROC BindBufferRange = nullptr;
    PFNGLBLENDCOLORPROC BlendColor = nullptr;
    PFNGLGENSAMPLERSPROC GenSamplers = nullptr;
    PFNGLDELETESAMPLERSPROC DeleteSamplers = nullptr;
    PFNGLBINDSAMPLERPROC BindSampler = nullptr;
    PFNGLSAMPLEMASKIPROC SampleMaski = nullptr;
    PFNGLDRAWARRAYSPROC DrawArrays = nullptr;
    PFNGLGETUNIFORMLOCATIONPROC GetUniformLocation = nullptr;
    PFNGLUNIFORM1IPROC Uniform1i = nullptr;
    PFNGLGETINTEGERI_VPROC GetIntegeri_v = nullptr;
    PFNGLDELETEBUFFERSPROC DeleteBuffers = nullptr;
    PFNGLDEBUGMESSAGECALLBACKPROC DebugMessageCallback = nullptr;
    PFNGLDEBUGMESSAGECONTROLPROC DebugMessageControl = nullptr;
    PFNGLDEBUGMESSAGEINSERTPROC DebugMessageInsert = nullptr;
    PFNGLFINISHPROC Finish = nullptr;
    PFNGLBLENDFUNCPROC BlendFunc = nullptr;
    PFNGLBLENDEQUATIONPROC BlendEquation = nullptr;
    // The mini-engine's GL scene renderer (Tests/MiniEngine/GLSceneRenderer.cpp) and its tests.
    PFNGLGENVERTEXARRAYSPROC GenVertexArrays = nullptr;
    PFNGLDELETEVERTEXARRAYSPROC DeleteVertexArrays = nullptr;
    PFNGLBINDVERTEXARRAYPROC BindVertexArray = nullptr;
    PFNGLVERTEXATTRIBPOINTERPROC VertexAttribPointer = nullptr;
    PFNGLENABLEVERTEXATTRIBARRAYPROC EnableVertexAttribArray = nullptr;
    PFNGLDRAWELEMENTSPROC DrawElements = nullptr;
    PFNGLDRAWBUFFERPROC DrawBuffer = nullptr;
    PFNGLDRAWBUFFERSPROC DrawBuffers = nullptr;
    PFNGLREADBUFFERPROC ReadBuffer = nullptr;
    PFNGLCLEARBUFFERFVPROC ClearBufferfv = nullptr;
    PFNGLCOPYIMAGESUBDATAPROC CopyImageSubData = nullptr;
    PFNGLCLIPCONTROLPROC ClipControl = nullptr;
    PFNGLDEPTHFUNCPROC DepthFunc = nullptr;
    PFNGLDEPTHMASKPROC DepthMask = nullptr;
    PFNGLDEPTHRANGEFPROC DepthRangef = nullptr;
    PFNGLCOLORMASKPROC ColorMask = nullptr;
    PFNGLFRONTFACEPROC FrontFace = nullptr;
    PFNGLPOLYGONMODEPROC PolygonMode = nullptr;
    PFNGLUNIFORMMATRIX4FVPROC UniformMatrix4fv = nullptr;
    PFNGLUNIFORM4FVPROC Uniform4fv = nullptr;
    PFNGLGETFRAMEBUFFERATTACHMENTPARAMETERIVPROC GetFramebufferAttachmentParameteriv = nullptr;
};

// Fills *out with every entry point of GLFunctions from getProcAddress("glName", user), with the
// context they belong to current (eglGetProcAddress, glfwGetProcAddress, ... through a shim).
// True when every one was found; otherwise false, *missing (when given) lists the names not
// found in the table's order ("glCopyImageSubData, glClipControl") and their members are null.
bool LoadGLFunctions(void* (*getProcAddress)(const char* name, void* user), void* user,
                     GLFunctions* out, std::string* missing);

class GLTestDevice {
public:
    // Creates the display and a core-profile debug context of at least the version asked for
    // (drivers may give a later one: llvmpipe answers 3.2 with 4.5) and makes it current; on
    // failure ok() is false and error() names the call that failed and the EGL or GL error.
    // Below 3.2 there is no profile to ask for (llvmpipe then gives 4.5 compatibility).
    explicit GLTestDevice(int major = 4, int minor = 5);
    ~GLTestDevice();
    GLTestDevice(const GLTestDevice&) = delete;
    GLTestDevice& operator=(const GLTestDevice&) = delete;

    bool ok() const { return error_.empty(); }
    const std::string& error() const { return error_; }

    // The context's real version and renderer (GL_MAJOR_VERSION, GL_MINOR_VERSION, GL_RENDERER).
    int majorVersion() const { return major_; }
    int minorVersion() const { return minor_; }
    std::string renderer() const { return renderer_; }

    // What the library's hbao::gl::ContextCreateInfo::getProcAddress takes (user is unused).
    static void* GetProcAddress(const char* name, void* user);
    // The device's own entry points, for the raw GL calls a test makes.
    const GLFunctions& gl() const { return gl_; }

    // The debug messages recorded so far, and GL errors the helpers saw, one string each.
    const std::vector<std::string>& messages() const { return messages_; }
    void ClearMessages() { messages_.clear(); }

    // A GL_TEXTURE_2D with one level of immutable storage, nearest filtering, clamped to edge.
    // Data, when given, is row-major floats with `channels` (1, 2 or 4) per texel (one for depth
    // formats). The previous GL_TEXTURE_2D binding of the active unit and the unpack state are
    // restored. 0 when creation failed (the reason is in messages()).
    GLuint CreateTexture2D(GLenum internalFormat, uint32_t width, uint32_t height,
                           const float* rgbaOrRed = nullptr, int channels = 1);
    // A GL_TEXTURE_2D_MULTISAMPLE with fixed sample locations; 0 when creation failed.
    GLuint CreateTexture2DMultisample(GLenum internalFormat, uint32_t width, uint32_t height,
                                      uint32_t samples);
    // Reads level 0 of a GL_TEXTURE_2D back as floats: format GL_RED, GL_RG, GL_RGBA or
    // GL_DEPTH_COMPONENT, after a glMemoryBarrier for image stores (GL 4.2 and later). The
    // size must be the texture's. Empty on failure (recorded in messages()); the GL_TEXTURE_2D
    // binding of the active unit and the pack state are restored.
    std::vector<float> Download(GLuint texture, GLenum format, uint32_t width, uint32_t height);
    // A framebuffer with the texture (2D or 2D multisample) as colour attachment 0; 0 when it is
    // not complete (recorded in messages()). The draw and read framebuffer bindings are restored.
    GLuint CreateFramebuffer(GLuint colourTexture);
    void DeleteTexture(GLuint texture);
    void DeleteFramebuffer(GLuint framebuffer);
    void Finish();

private:
    static void APIENTRY OnMessage(GLenum source, GLenum type, GLuint id, GLenum severity,
                                   GLsizei length, const GLchar* message, const void* user);
    // Records "GL error 0x... after <call>" for every error raised; true when there was none.
    bool CheckError(const char* call);

    std::string error_;
    std::vector<std::string> messages_;
    GLFunctions gl_;
    void* display_ = nullptr;  // EGLDisplay
    void* context_ = nullptr;  // EGLContext
    bool initialized_ = false;
    int major_ = 0, minor_ = 0;
    std::string renderer_;
};

}  // namespace hbao::testing

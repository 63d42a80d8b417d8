// The GL entry points the context calls, fetched once through the application's get-proc-address
// function: the library links no GL loader. A missing entry point fails context creation with
// Status::GLNullFunctionPointer naming it, so nothing is ever called through a null pointer.
#pragma once

#include <GL/glcorearb.h>
#include <hbao/GL.h>

namespace hbao::gl {

// The entry points of GL 3.2 core that both paths call, as X(PFN type, name without "gl").
#define HBAO_GL_FUNCTIONS(X)                                                             \
    X(PFNGLGETERRORPROC, GetError)                                                       \
    X(PFNGLGETINTEGERVPROC, GetIntegerv)                                                 \
    X(PFNGLGETINTEGERI_VPROC, GetIntegeri_v)                                             \
    X(PFNGLGETINTEGER64I_VPROC, GetInteger64i_v)                                         \
    X(PFNGLGETBOOLEANI_VPROC, GetBooleani_v)                                             \
    X(PFNGLGETBOOLEANVPROC, GetBooleanv)                                                 \
    X(PFNGLGETFLOATVPROC, GetFloatv)                                                     \
    X(PFNGLGETSTRINGPROC, GetString)                                                     \
    X(PFNGLGETSTRINGIPROC, GetStringi)                                                   \
    X(PFNGLISENABLEDPROC, IsEnabled)                                                     \
    X(PFNGLENABLEPROC, Enable)                                                           \
    X(PFNGLDISABLEPROC, Disable)                                                         \
    X(PFNGLISTEXTUREPROC, IsTexture)                                                     \
    X(PFNGLISFRAMEBUFFERPROC, IsFramebuffer)                                             \
    X(PFNGLGENTEXTURESPROC, GenTextures)                                                 \
    X(PFNGLDELETETEXTURESPROC, DeleteTextures)                                           \
    X(PFNGLBINDTEXTUREPROC, BindTexture)                                                 \
    X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                             \
    X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                                   \
    X(PFNGLTEXIMAGE3DPROC, TexImage3D)                                                   \
    X(PFNGLTEXPARAMETERIPROC, TexParameteri)                                             \
    X(PFNGLGETTEXLEVELPARAMETERIVPROC, GetTexLevelParameteriv)                           \
    X(PFNGLGENBUFFERSPROC, GenBuffers)                                                   \
    X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                             \
    X(PFNGLBINDBUFFERPROC, BindBuffer)                                                   \
    X(PFNGLBUFFERDATAPROC, BufferData)                                                   \
    X(PFNGLBUFFERSUBDATAPROC, BufferSubData)                                             \
    X(PFNGLBINDBUFFERBASEPROC, BindBufferBase)                                           \
    X(PFNGLBINDBUFFERRANGEPROC, BindBufferRange)                                         \
    X(PFNGLCREATESHADERPROC, CreateShader)                                               \
    X(PFNGLSHADERSOURCEPROC, ShaderSource)                                               \
    X(PFNGLCOMPILESHADERPROC, CompileShader)                                             \
    X(PFNGLGETSHADERIVPROC, GetShaderiv)                                                 \
    X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                                       \
    X(PFNGLDELETESHADERPROC, DeleteShader)                                               \
    X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                             \
    X(PFNGLATTACHSHADERPROC, AttachShader)                                               \
    X(PFNGLLINKPROGRAMPROC, LinkProgram)                                                 \
    X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                               \
    X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                                     \
    X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                             \
    X(PFNGLUSEPROGRAMPROC, UseProgram)                                                   \
    X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                                   \
    X(PFNGLUNIFORM1IPROC, Uniform1i)                                                     \
    X(PFNGLGETFRAMEBUFFERATTACHMENTPARAMETERIVPROC, GetFramebufferAttachmentParameteriv) \
    X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                                         \
    X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                                         \
    X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                                   \
    X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)                               \
    X(PFNGLFRAMEBUFFERTEXTURELAYERPROC, FramebufferTextureLayer)                         \
    X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                           \
    X(PFNGLDRAWBUFFERSPROC, DrawBuffers)                                                 \
    X(PFNGLVIEWPORTPROC, Viewport)                                                       \
    X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)                                     \
    X(PFNGLBLENDEQUATIONSEPARATEPROC, BlendEquationSeparate)                             \
    X(PFNGLBLENDCOLORPROC, BlendColor)                                                   \
    X(PFNGLCOLORMASKPROC, ColorMask)                                                     \
    X(PFNGLPOLYGONMODEPROC, PolygonMode)                                                 \
    X(PFNGLDRAWARRAYSPROC, DrawArrays)                                                   \
    X(PFNGLFLUSHPROC, Flush)                                                             \
    X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                                         \
    X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                                   \
    X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                                         \
    X(PFNGLGENQUERIESPROC, GenQueries)                                                   \
    X(PFNGLDELETEQUERIESPROC, DeleteQueries)                                             \
    X(PFNGLGETQUERYOBJECTIVPROC, GetQueryObjectiv)

// GL 3.3 (or ARB_sampler_objects, ARB_timer_query) and GL 4.5 (or ARB_direct_state_access):
// used where present. Without sampler objects the inputs are read with their own texture
// parameters (texelFetch ignores filtering); without timer queries enableTimestamps is refused;
// without direct state access an input's target cannot be asked without binding it on the target
// the call declares, so only its size and samples are checked.
#define HBAO_GL_OPTIONAL_FUNCTIONS(X)                        \
    X(PFNGLGENSAMPLERSPROC, GenSamplers)                     \
    X(PFNGLDELETESAMPLERSPROC, DeleteSamplers)               \
    X(PFNGLSAMPLERPARAMETERIPROC, SamplerParameteri)         \
    X(PFNGLBINDSAMPLERPROC, BindSampler)                     \
    X(PFNGLQUERYCOUNTERPROC, QueryCounter)                   \
    X(PFNGLGETQUERYOBJECTUI64VPROC, GetQueryObjectui64v)     \
    X(PFNGLGETTEXTUREPARAMETERIVPROC, GetTextureParameteriv) \
    X(PFNGLGETTEXTURELEVELPARAMETERIVPROC, GetTextureLevelParameteriv)

// The compute path's, GL 4.3.
#define HBAO_GL_COMPUTE_FUNCTIONS(X)                   \
    X(PFNGLDISPATCHCOMPUTEPROC, DispatchCompute)       \
    X(PFNGLMEMORYBARRIERPROC, MemoryBarrier)           \
    X(PFNGLBINDIMAGETEXTUREPROC, BindImageTexture)     \
    X(PFNGLCLEARBUFFERSUBDATAPROC, ClearBufferSubData) \
    X(PFNGLCOPYBUFFERSUBDATAPROC, CopyBufferSubData)   \
    X(PFNGLGETBUFFERSUBDATAPROC, GetBufferSubData)

struct GLFunctions {
#define HBAO_GL_MEMBER(type, name) type name = nullptr;
    HBAO_GL_FUNCTIONS(HBAO_GL_MEMBER)
    HBAO_GL_OPTIONAL_FUNCTIONS(HBAO_GL_MEMBER)
    HBAO_GL_COMPUTE_FUNCTIONS(HBAO_GL_MEMBER)
#undef HBAO_GL_MEMBER
};

// Fetches "gl" + each name of the 3.2 list (and the compute list when asked); fails on the first
// one the application's function does not know. The optional ones may stay null.
Result LoadFunctions(GetProcAddressFunction getProcAddress, void* user, bool compute,
                     GLFunctions* functions);

}  // namespace hbao::gl

// The GL entry points the context calls, fetched once through the application's get-proc-address
// function: the library links no GL loader. A missing entry point fails context creation with
// Status::GLNullFunctionPointer naming it, so nothing is ever called through a null pointer.
#pragma once

#include <GL/glcorearb.h>
#include <hbao/GL.h>

namespace hbao::gl {

// Every entry point, as X(PFN type, name without the gl prefix). GL 4.3 core.
#define HBAO_GL_FUNCTIONS(X)                                                             \
    X(PFNGLGETERRORPROC, GetError)                                                       \
    X(PFNGLGETINTEGERVPROC, GetIntegerv)                                                 \
    X(PFNGLGETINTEGERI_VPROC, GetIntegeri_v)                                             \
    X(PFNGLGETINTEGER64I_VPROC, GetInteger64i_v)                                         \
    X(PFNGLGETBOOLEANI_VPROC, GetBooleani_v)                                             \
    X(PFNGLGETFLOATVPROC, GetFloatv)                                                     \
    X(PFNGLGETSTRINGPROC, GetString)                                                     \
    X(PFNGLISENABLEDPROC, IsEnabled)                                                     \
    X(PFNGLISTEXTUREPROC, IsTexture)                                                     \
    X(PFNGLISFRAMEBUFFERPROC, IsFramebuffer)                                             \
    X(PFNGLGENTEXTURESPROC, GenTextures)                                                 \
    X(PFNGLDELETETEXTURESPROC, DeleteTextures)                                           \
    X(PFNGLBINDTEXTUREPROC, BindTexture)                                                 \
    X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                             \
    X(PFNGLTEXSTORAGE2DPROC, TexStorage2D)                                               \
    X(PFNGLTEXSTORAGE3DPROC, TexStorage3D)                                               \
    X(PFNGLTEXPARAMETERIPROC, TexParameteri)                                             \
    X(PFNGLGETTEXLEVELPARAMETERIVPROC, GetTexLevelParameteriv)                           \
    X(PFNGLGENSAMPLERSPROC, GenSamplers)                                                 \
    X(PFNGLDELETESAMPLERSPROC, DeleteSamplers)                                           \
    X(PFNGLSAMPLERPARAMETERIPROC, SamplerParameteri)                                     \
    X(PFNGLBINDSAMPLERPROC, BindSampler)                                                 \
    X(PFNGLBINDIMAGETEXTUREPROC, BindImageTexture)                                       \
    X(PFNGLGENBUFFERSPROC, GenBuffers)                                                   \
    X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                             \
    X(PFNGLBINDBUFFERPROC, BindBuffer)                                                   \
    X(PFNGLBUFFERDATAPROC, BufferData)                                                   \
    X(PFNGLBUFFERSUBDATAPROC, BufferSubData)                                             \
    X(PFNGLBINDBUFFERBASEPROC, BindBufferBase)                                           \
    X(PFNGLBINDBUFFERRANGEPROC, BindBufferRange)                                         \
    X(PFNGLCLEARBUFFERSUBDATAPROC, ClearBufferSubData)                                   \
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
    X(PFNGLDISPATCHCOMPUTEPROC, DispatchCompute)                                         \
    X(PFNGLMEMORYBARRIERPROC, MemoryBarrier)                                             \
    X(PFNGLGETFRAMEBUFFERATTACHMENTPARAMETERIVPROC, GetFramebufferAttachmentParameteriv) \
    X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                                         \
    X(PFNGLGENQUERIESPROC, GenQueries)                                                   \
    X(PFNGLDELETEQUERIESPROC, DeleteQueries)                                             \
    X(PFNGLQUERYCOUNTERPROC, QueryCounter)                                               \
    X(PFNGLGETQUERYOBJECTIVPROC, GetQueryObjectiv)                                       \
    X(PFNGLGETQUERYOBJECTUI64VPROC, GetQueryObjectui64v)

struct GLFunctions {
#define HBAO_GL_MEMBER(type, name) type name = nullptr;
    HBAO_GL_FUNCTIONS(HBAO_GL_MEMBER)
#undef HBAO_GL_MEMBER
};

// Fetches "gl" + each name; fails on the first one the application's function does not know.
Result LoadFunctions(GetProcAddressFunction getProcAddress, void* user, GLFunctions* functions);

}  // namespace hbao::gl

// The OpenGL context (GL 3.2 core and later). Like the original, the library links no GL loader:
// the application hands it a get-proc-address function, and an entry point it cannot find is
// reported as Status::GLNullFunctionPointer naming the function.
#pragma once

#include <hbao/HBAO.h>

namespace hbao::gl {

using GLuintType = unsigned int;
using GLenumType = unsigned int;
using GetProcAddressFunction = void* (*)(const char* name, void* user);

struct ContextCreateInfo {
    GetProcAddressFunction getProcAddress = nullptr;
    void* user = nullptr;
    // Timestamp queries before the first pass and after each (GetTimings), read back without
    // waiting; one set per call in flight (views per frame times frames queued).
    bool enableTimestamps = false;
    uint32_t maxCallsInFlight = 8;
    // The path is chosen from the current context's version: compute shaders on GL 4.3 and
    // later, full-screen fragment passes on GL 3.2-4.2 (which need GL_ARB_shading_language_420pack
    // below 4.2, and GL_ARB_shader_bit_encoding and GL_ARB_explicit_attrib_location on 3.2). This
    // takes the fragment path on any version: for tests, and for drivers whose compute is slow.
    bool forceFragmentPath = false;
    BlurPasses blurPasses = BlurPasses::Auto;  // the compute path's; the fragment path takes two
    CustomHeap heap;
    Version headerVersion = kHeaderVersion;
};

struct Texture {
    GLenumType target = 0;  // GL_TEXTURE_2D or GL_TEXTURE_2D_MULTISAMPLE
    GLuintType name = 0;
    TextureInfo info;
};

// A texture is absent (no second layer, no normals) when its name is 0.
using InputData = InputDataOf<Texture>;

// The output goes to colour attachment 0 of the framebuffer (any framebuffer, the default one
// included), over the viewport. The compute path writes it with image stores when that attachment
// is a texture (level 0, not layered) of format GL_RGBA8, GL_RGBA16F or GL_RGBA32F (multisampled
// within GL_MAX_IMAGE_SAMPLES); otherwise, and for a custom blend state, a full-screen draw with
// the blend state writes it, as every output of the fragment path is written.
struct OutputTarget {
    GLuintType framebuffer = 0;  // draw framebuffer whose colour attachment 0 receives the result
    TextureInfo info;
};
using OutputData = OutputDataOf<OutputTarget>;

class Context : public ContextBase {
public:
    using ContextBase::PreCreateTargets;
    // Saves and restores every piece of GL state it touches.
    // Texture row 0 is the bottom of a GL image: a GL application's depth projection has
    // projection.ndcYAtFirstRow = NdcYAtFirstRow::MinusOne (and usually
    // clipDepthRange = MinusOneToOne).
    virtual Result RenderAO(const InputData& input, const Parameters& parameters,
                            const OutputData& output) = 0;

protected:
    ~Context() override = default;
};

Result CreateContext(const ContextCreateInfo& createInfo, Context** context);

}  // namespace hbao::gl

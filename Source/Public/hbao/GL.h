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
    CustomHeap heap;
    Version headerVersion = kHeaderVersion;
};

struct Texture {
    GLenumType target = 0;  // GL_TEXTURE_2D or GL_TEXTURE_2D_MULTISAMPLE
    GLuintType name = 0;
    TextureInfo info;
};

struct InputData {
    DepthDesc depth;
    Texture depthTexture;
    Texture secondDepthTexture;  // name 0: no second layer
    NormalDesc normals;
    Texture normalTexture;
};

struct OutputData {
    OutputDesc desc;
    GLuintType framebuffer = 0;  // draw framebuffer whose colour attachment 0 receives the result
    TextureInfo info;
};

class Context : public ContextBase {
public:
    // Saves and restores every piece of GL state it touches.
    virtual Result RenderAO(const InputData& input, const Parameters& parameters,
                            const OutputData& output) = 0;

protected:
    ~Context() override = default;
};

Result CreateContext(const ContextCreateInfo& createInfo, Context** context);

}  // namespace hbao::gl

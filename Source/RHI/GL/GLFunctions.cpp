#include "RHI/GL/GLFunctions.h"

#include "Core/ResultBuilder.h"

namespace hbao::gl {

Result LoadFunctions(GetProcAddressFunction getProcAddress, void* user, bool compute,
                     GLFunctions* functions) {
    if (getProcAddress == nullptr) {
        return core::Fail(Status::NullArgument, "createInfo.getProcAddress is null");
    }
#define HBAO_GL_LOAD(type, name)                                                   \
    functions->name = reinterpret_cast<type>(getProcAddress("gl" #name, user));    \
    if (functions->name == nullptr) {                                              \
        return core::Fail(Status::GLNullFunctionPointer,                           \
                          "createInfo.getProcAddress returned null for gl" #name); \
    }
    HBAO_GL_FUNCTIONS(HBAO_GL_LOAD)
    if (compute) {
        HBAO_GL_COMPUTE_FUNCTIONS(HBAO_GL_LOAD)
    }
#undef HBAO_GL_LOAD
#define HBAO_GL_LOAD_OPTIONAL(type, name) \
    functions->name = reinterpret_cast<type>(getProcAddress("gl" #name, user));
    HBAO_GL_OPTIONAL_FUNCTIONS(HBAO_GL_LOAD_OPTIONAL)
#undef HBAO_GL_LOAD_OPTIONAL
    return core::Success();
}

}  // namespace hbao::gl

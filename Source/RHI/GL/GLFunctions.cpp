#include "RHI/GL/GLFunctions.h"

#include "Core/ResultBuilder.h"

namespace hbao::gl {

Result LoadFunctions(GetProcAddressFunction getProcAddress, void* user, GLFunctions* functions) {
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
#undef HBAO_GL_LOAD
    return core::Success();
}

}  // namespace hbao::gl

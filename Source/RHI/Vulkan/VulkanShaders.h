// The embedded SPIR-V of every shader variant (compiled by Shaders/CMakeLists.txt).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace hbao::vk {

struct ShaderCode {
    const char* name;
    const uint32_t* words;
    size_t bytes;
};

// Null when no variant has that name.
const ShaderCode* FindShader(std::string_view name);

}  // namespace hbao::vk

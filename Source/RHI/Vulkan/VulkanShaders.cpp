#include "RHI/Vulkan/VulkanShaders.h"

#include "ShaderTable.inc"

namespace hbao::vk {
namespace {

#define HBAO_SHADER(name) ShaderCode{#name, kSpirv_##name, sizeof(kSpirv_##name)},
const ShaderCode kShaders[] = {HBAO_SHADER_LIST};
#undef HBAO_SHADER

}  // namespace

const ShaderCode* FindShader(std::string_view name) {
    for (const ShaderCode& shader : kShaders)
        if (name == shader.name) return &shader;
    return nullptr;
}

}  // namespace hbao::vk

#include "DXBCShaders.h"

#include <cstring>

namespace hbao::dxbc {
namespace {

#include "DXBCVariants.inc"

constexpr DxbcShader kShaders[] = {HBAO_DXBC_ALL_ENTRIES};

}  // namespace

const DxbcShader* FindDxbc(const char* variant, const int32_t (&values)[kSwitchCount]) {
    for (const DxbcShader& shader : kShaders) {
        if (std::strcmp(shader.variant, variant) != 0) continue;
        bool same = true;
        for (uint32_t i = 0; i < kSwitchCount && same; ++i)
            same = (shader.readSwitches & (1u << i)) == 0 || shader.values[i] == values[i];
        if (same) return &shader;
    }
    return nullptr;
}

const DxbcShader* DxbcShaders(size_t* count) {
    *count = sizeof(kShaders) / sizeof(kShaders[0]);
    return kShaders;
}

}  // namespace hbao::dxbc

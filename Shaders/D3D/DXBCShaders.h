// The D3D compute shaders: DXBC (shader model 5.0) built from the project's GLSL for every module
// variant and every prebuilt set of switch values (Shaders/D3D/CMakeLists.txt,
// PrebuiltSwitches.txt), embedded in the library. A backend finds a pass's code by the variant
// name and switch values every backend computes (Source/Core/ShaderVariants.h: ShaderVariantName,
// PassSwitchValues); D3D has no specialisation constants, so each set of values is its own DXBC.
// No multisampled-output (_msout) variant exists: SM 5 has no multisampled UAVs.
#pragma once

#include <cstddef>
#include <cstdint>

#include "HBAOSwitches.h"

namespace hbao::dxbc {

#define HBAO_DXBC_COUNT_SWITCH(id, type, name, value) +1
constexpr uint32_t kSwitchCount = 0 HBAO_SPECIALISED_SWITCHES(HBAO_DXBC_COUNT_SWITCH);
#undef HBAO_DXBC_COUNT_SWITCH

struct DxbcShader {
    const char* variant;  // <module>[_<format>][_msin], as the SPIR-V of the same variant
    const char* sets;     // the prebuilt sets it was built for, '/'-separated
    // Bit i set: the module's code depends on switch i (the build checks it), and a lookup compares
    // it; the other switches' values are the GLSL defaults and are not compared.
    uint32_t readSwitches;
    int32_t values[kSwitchCount];  // indexed by switch id (constant_id)
    const unsigned char* code;
    size_t size;
};

// The DXBC of `variant` built with these values of the switches it reads, indexed by switch id;
// null when that variant or combination was not built.
const DxbcShader* FindDxbc(const char* variant, const int32_t (&values)[kSwitchCount]);

// Every entry, for listing and tests.
const DxbcShader* DxbcShaders(size_t* count);

}  // namespace hbao::dxbc

// What every backend compiles for a pass: the shader module, its variant (the resource types:
// multisampled inputs, the output's format and sample type) and the values of its specialised
// switches, all from the one list in Shaders/HBAOSwitches.h.
#pragma once

#include <cstdint>

#include "Core/PassPlan.h"
#include "HBAOSwitches.h"

namespace hbao::core {

// One enumerator per specialised switch, in the list's order (which is its constant_id).
enum class SwitchId : uint32_t {
#define HBAO_SWITCH_ENUM(id, type, name, value) name = id,
    HBAO_SPECIALISED_SWITCHES(HBAO_SWITCH_ENUM)
#undef HBAO_SWITCH_ENUM
};

struct SwitchInfo {
    uint32_t id;           // Vulkan constant_id
    const char* name;      // the GLSL constant; GL defines name_VALUE
    bool isBool;           // GL writes true/false rather than a number
    int32_t defaultValue;  // the value the GLSL declares
};

#define HBAO_SWITCH_COUNT_ONE(id, type, name, value) +1
constexpr uint32_t kSwitchCount = 0 HBAO_SPECIALISED_SWITCHES(HBAO_SWITCH_COUNT_ONE);
#undef HBAO_SWITCH_COUNT_ONE

// The list, in constant_id order (the list's ids count up from 0; a test checks it).
const SwitchInfo (&Switches())[kSwitchCount];

// The switch values of one pass: the frame's (FeatureSwitches) with the pass's own (whether it
// writes the output, which blur axis), indexed by SwitchId.
struct SwitchValues {
    int32_t values[kSwitchCount];
    int32_t& operator[](SwitchId id) { return values[static_cast<uint32_t>(id)]; }
    int32_t operator[](SwitchId id) const { return values[static_cast<uint32_t>(id)]; }
};
SwitchValues PassSwitchValues(const FeatureSwitches& features, const PlannedPass& pass);
// Every switch at the default its GLSL declares.
SwitchValues DefaultSwitchValues();

// The module a pass runs and which variant axes it has (HBAO_SHADER_MODULES).
struct PassShader {
    const char* name;    // Shaders/<name>.comp; null for the graphics composite
    bool inputVariant;   // compiled for multisampled inputs (it reads them)
    bool outputVariant;  // compiled per output format and sample count (it stores the output)
};
PassShader ShaderFor(PassKind kind);

// The variant's name, as Shaders/CMakeLists.txt names the embedded SPIR-V:
// <module>[_<format>][_msin][_msout]. `outputFormat` is the output's GLSL format qualifier
// (rgba8, rgba16f, rgba32f).
constexpr uint32_t kVariantNameSize = 48;
void ShaderVariantName(const PassShader& shader, const char* outputFormat, bool msaaInput,
                       bool msaaOutput, char (&name)[kVariantNameSize]);

}  // namespace hbao::core

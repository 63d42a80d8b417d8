// What every backend compiles for a pass: the shader (Shaders/<name>.comp) and the values of its
// switches (Shaders/HBAOCommon.glsl: specialisation constants on Vulkan, defines on GL), in the
// switches' constant_id order.
#pragma once

#include <cstdint>

#include "Core/PassPlan.h"

namespace hbao::core {

constexpr int kSwitchCount = 17;
// The two switches that differ between the passes of one frame (the rest are the frame's).
constexpr int kSwitchWriteOutput = 13;
constexpr int kSwitchBlurAxis = 14;

// The frame's switch values; WriteOutput and BlurAxis are 0 until ForPass sets them.
void FillSwitchValues(const FeatureSwitches& features, int32_t (&values)[kSwitchCount]);
// The frame's values with the pass's own two.
void SetPassSwitches(const PlannedPass& pass, int32_t (&values)[kSwitchCount]);

struct PassShader {
    const char* name;    // Shaders/<name>.comp; null for the graphics composite
    bool outputVariant;  // compiled per output format and sample count (it stores the output)
    bool inputVariant;   // compiled for multisampled inputs (it reads them)
};
PassShader ShaderFor(PassKind kind);

}  // namespace hbao::core

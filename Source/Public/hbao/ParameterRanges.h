// Every field of Parameters with its default, its accepted values and when it is checked, in one
// table: ValidateParameters checks by it, and an integration (the plugin's console variables, an
// editor's sliders) declares its controls from it, so no range is written twice.
#pragma once

#include <hbao/Parameters.h>

#include <cstdint>
#include <span>

namespace hbao {

// One per field of Parameters, in the order of the struct (which is the order ValidateParameters
// reports the first bad field in).
enum class ParameterId : uint32_t {
    Radius,
    Bias,
    SmallScaleAO,
    LargeScaleAO,
    PowerExponent,
    ForegroundAOEnable,
    ForegroundAOViewDepth,
    BackgroundAOEnable,
    BackgroundAOViewDepth,
    DepthStorage,
    DepthClampMode,
    DepthThresholdEnable,
    DepthThresholdMaxViewDepth,
    DepthThresholdSharpness,
    BlurEnable,
    BlurRadius,
    BlurSharpness,
    BlurSharpnessProfileEnable,
    BlurSharpnessProfileForegroundScale,
    BlurSharpnessProfileForegroundViewDepth,
    BlurSharpnessProfileBackgroundViewDepth,
    StepCount,
    EnableDualLayerAO,
    None,  // no field: an entry checked whatever the other fields hold, or no lower-bound field
};
inline constexpr uint32_t kParameterCount = static_cast<uint32_t>(ParameterId::None);

enum class ParameterType : uint32_t { Bool, Float, Enum };

// The upper bound of a field that has none; finite so that a refusal can print it.
inline constexpr double kUnboundedParameter = 3.4e38;

// The blur weighs a tap by exp2(-(dz * sharpness)^2) in float, where the profile's foreground
// sharpness is ForegroundScale * blur.sharpness / metersToViewSpaceUnits. A sharpness that rounds
// to float infinity makes a tap at the same depth (dz = 0) weigh inf * 0 = NaN, and the whole
// blurred image NaN or 0; a finite one, however large, only weighs the other taps 0. So the
// scale times the largest blur.sharpness (16) must stay within the largest float: any scale up
// to FLT_MAX / 16 would. The bound is 1e10, far inside that and already a blur that stops at a
// depth step of 1e-10 units, because 1e10 is a float whose decimal text is exact, so a console
// prints the bound as the value it accepts. The division by metersToViewSpaceUnits is checked
// per frame.
inline constexpr double kMaxBlurSharpness = 16.0;
inline constexpr double kMaxFloat = 3.4028234663852886e38;  // FLT_MAX
inline constexpr double kMaxBlurSharpnessForegroundScale = 1e10;
static_assert(kMaxBlurSharpnessForegroundScale * kMaxBlurSharpness < kMaxFloat);

struct ParameterRange {
    ParameterId id;
    const char* path;  // as a refusal names it: "parameters.blur.sharpness"
    double (*get)(const Parameters&);
    void (*set)(Parameters&, double);  // Enum and Bool values are converted, not checked
    ParameterType type;
    double defaultValue;  // what Parameters{} holds; an Enum's underlying value, a Bool's 0 or 1
    double low;           // Float: [low, high], or (low, high] when lowOpen; Enum: the values' span
    double high;
    bool lowOpen;
    // The Bool field that turns this one's feature on: while it is off (or its own feature is),
    // the field is not looked at. None: always checked.
    ParameterId enabledBy;
    // Float: the field must also be greater than this other field's value.
    ParameterId greaterThan;
    std::span<const uint32_t> values;  // Enum: every value accepted
    const char* help;                  // one line, as a console or a tooltip shows it
};

// Every field, indexed by ParameterId.
std::span<const ParameterRange> ParameterRanges();
// nullptr for ParameterId::None or a value past it.
const ParameterRange* FindParameterRange(ParameterId id);

// Whether ValidateParameters looks at the field in these parameters: every Bool field that
// enables it, directly or through an enclosing feature, is on.
bool IsParameterInUse(const Parameters& parameters, ParameterId id);

// A field read only while its feature is on keeps its default while the feature is off, and that
// default may be the open low bound ("> 0 when enabled", default 0). A control that stores the
// field must accept that default too, so its low bound is closed there.
constexpr bool IsLowOpenWhereStored(const ParameterRange& range) {
    return range.lowOpen && range.defaultValue != range.low;
}

}  // namespace hbao

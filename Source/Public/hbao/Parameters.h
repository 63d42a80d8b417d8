// Every tuning parameter of HBAO+, with the original's default and range. A value outside its
// range is refused (Status::ParameterOutOfRange, the detail names the field and the range) rather
// than clamped, so that a mistake shows instead of silently changing the picture.
#pragma once

#include <cstdint>

namespace hbao {

enum class DepthStorage : uint32_t { FP16, FP32 };  // precision of the sampled view depths
enum class DepthClampMode : uint32_t { ClampToEdge, ClampToBorder };  // off-screen samples
enum class StepCount : uint32_t { Four = 4, Eight = 8 };              // steps per direction
enum class BlurRadius : uint32_t { Two = 2, Four = 4 };               // taps on each side

// Scales the projected radius up so distant geometry keeps a minimum kernel size.
struct BackgroundAO {
    bool enable = false;
    float backgroundViewDepth = 0.0f;  // > 0 when enabled; view-space units
};

// Scales the projected radius down so close geometry (a weapon, a hand) is not over-occluded.
struct ForegroundAO {
    bool enable = false;
    float foregroundViewDepth = 0.0f;  // > 0 when enabled; view-space units
};

// Fades AO out beyond maxViewDepth: AO *= saturate((1 - viewZ / maxViewDepth) * sharpness).
struct DepthThreshold {
    bool enable = false;
    float maxViewDepth = 0.0f;  // > 0 when enabled; view-space units
    float sharpness = 100.0f;   // >= 0
};

// Varies the blur sharpness with view depth, from foregroundSharpnessScale * sharpness at
// foregroundViewDepth to sharpness at backgroundViewDepth.
struct BlurSharpnessProfile {
    bool enable = false;
    // >= 0 and <= kMaxBlurSharpnessForegroundScale (1e10): the sharpness it scales
    // must stay a finite float (hbao/ParameterRanges.h says why).
    float foregroundSharpnessScale = 4.0f;
    float foregroundViewDepth = 0.0f;  // >= 0
    float backgroundViewDepth = 1.0f;  // > foregroundViewDepth
};

struct Blur {
    bool enable = true;
    BlurRadius radius = BlurRadius::Four;
    float sharpness = 16.0f;  // 0 - 16; 0 blurs across every edge
    BlurSharpnessProfile sharpnessProfile;
};

struct Parameters {
    float radius = 1.0f;         // metres, > 0
    float bias = 0.1f;           // 0 - 0.5: ignores samples at grazing angles (low-tessellation)
    float smallScaleAO = 1.0f;   // 0 - 2: weight of the nearest sample of each direction
    float largeScaleAO = 1.0f;   // 0 - 2: weight of the other samples
    float powerExponent = 2.0f;  // 1 - 4: final = pow(AO, powerExponent)
    ForegroundAO foregroundAO;
    BackgroundAO backgroundAO;
    DepthStorage depthStorage = DepthStorage::FP16;
    DepthClampMode depthClampMode = DepthClampMode::ClampToEdge;
    DepthThreshold depthThreshold;
    Blur blur;
    StepCount stepCount = StepCount::Four;
    bool enableDualLayerAO = false;  // needs the second depth layer
};

}  // namespace hbao

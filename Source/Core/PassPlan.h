// The pass plan: the passes and shader variants one frame needs, and nothing else. Every backend
// records exactly these passes, so a reader who knows one backend knows them all.
#pragma once

#include <hbao/HBAO.h>

#include <cstdint>

namespace hbao::core {

enum class PassKind : uint32_t {
    // Full res: hardware or view depths -> view depths (both layers), and the 16 quarter-res
    // slices of view depth (FP16 or FP32) that CoarseAO samples.
    LinearizeDepth,
    // Full res: view-space normals from view depths, for the normals debug view only. CoarseAO
    // rebuilds (or decodes given) normals inline: no pass, no normal target (the original
    // allocated one even when normals were given).
    ReconstructNormals,
    CoarseAO,  // per slice: 8 directions x StepCount steps
    // Slices -> full res AO, when nothing blurs and the graphics composite or the fragment path
    // needs it (BlurX reads the slices itself; a compute CoarseAO that writes the output stores
    // each texel at its pixel).
    ReinterleaveAO,
    BlurX,
    BlurY,
    BlurXY,        // both axes in one pass over a shared-memory tile (FeatureSwitches::fusedBlur)
    DebugNormals,  // writes the normal debug view to the output
    Composite,     // graphics pass for what compute cannot write: MSAA or custom blend
};
const char* PassName(PassKind kind);

// The switches the shaders are specialised on. A switch that is off compiles its logic out.
struct FeatureSwitches {
    DepthType depthType = DepthType::HardwareDepths;
    bool orthographic = false;
    bool dualLayer = false;
    bool inputNormals = false;
    bool fp16Depth = true;
    bool clampToBorder = false;
    uint32_t stepCount = 4;
    bool foregroundAO = false;  // off for orthographic projections, where it has no effect
    bool backgroundAO = false;  // likewise
    bool depthThreshold = false;
    uint32_t blurRadius = 0;  // 0: no blur
    bool blurSharpnessProfile = false;
    RenderMask renderMask = RenderMask::AmbientOcclusion;
    BlendMode blendMode = BlendMode::OverwriteRGB;
    uint32_t outputSampleCount = 1;
    bool computeWritesMultisampledOutput = false;  // a backend capability, see FrameDesc
    bool computeWritesOutput = true;               // likewise
    bool classifiesTiles = true;                   // likewise: GL's fragment path has no atomics
    bool fusedBlur = false;                        // likewise: BlurXY instead of BlurX + BlurY
    bool computePasses = true;                     // likewise: GL's fragment path draws them
};

// n / d rounded up, for any n: (n + d - 1) / d wraps round for n near UINT32_MAX, and a viewport
// that large is only refused later, against the device's limits (CheckTargetLimits).
constexpr uint32_t DivideRoundingUp(uint32_t n, uint32_t d) {
    return n / d + (n % d != 0 ? 1u : 0u);
}

// The per-tile classification grid: HBAO_TILE_SIZE full-resolution pixels square.
struct TileGrid {
    uint32_t x = 0, y = 0;
    // Saturates at UINT32_MAX: a grid no device can hold must not wrap round to a small one.
    uint32_t Count() const;
};
TileGrid TileGridFor(uint32_t width, uint32_t height);
// The tile buffer of `tileCount` tiles: nearest keys in [0, tiles), farthest in [tiles, 2 tiles),
// then the coverage counters (HBAOShared.h's HBAO_COVERAGE_*). Each call resets the nearest keys
// to all ones and everything after them to zero.
uint64_t TileBufferBytes(uint32_t tileCount);

// The workgroup a pass's shader declares, in threads (x, y) and slices (z): each pass's group
// count is its extent divided by this.
struct WorkgroupShape {
    uint32_t x, y, z;
};
WorkgroupShape WorkgroupShapeOf(PassKind kind);

struct PlannedPass {
    PassKind kind;
    uint32_t width;  // threads in x and y: texels of the pass's output
    uint32_t height;
    uint32_t layers;  // 16 for per-slice passes, else 1
    bool writesOutput;
    uint32_t groups[3];  // compute workgroups to dispatch (HBAOShared.h's group sizes)
};

struct PassPlan {
    static constexpr uint32_t kMaxPasses = 10;
    PlannedPass passes[kMaxPasses];
    uint32_t count = 0;
    FeatureSwitches features;
    uint32_t width = 0, height = 0;  // the viewport's
    // Tiles whose depth ranges LinearizeDepth records and CoarseAO and the blur read: 0 when the
    // plan has no CoarseAO or the backend cannot classify tiles.
    uint32_t tileCount = 0;

    bool Contains(PassKind kind) const;
    const PlannedPass* Find(PassKind kind) const;
};

// `features` must come from validated inputs; width/height are the viewport's.
PassPlan BuildPassPlan(const FeatureSwitches& features, uint32_t width, uint32_t height);

// MissingDeviceFeature, naming the limit, when a device cannot run the shaders' workgroups (256
// invocations: more than Vulkan's guaranteed 128, less than every desktop GPU and lavapipe offer;
// GL 4.3 guarantees 1024, so only the Vulkan backend asks).
Result CheckWorkgroupLimits(uint32_t maxInvocations, const uint32_t (&maxSize)[3]);

}  // namespace hbao::core

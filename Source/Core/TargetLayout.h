// The internal render targets a pass plan needs: formats and sizes, and nothing the plan does not
// read. Every backend allocates exactly these (once per viewport size and feature set), so the
// GPU memory a context reports is the same on every RHI.
#pragma once

#include <hbao/Status.h>

#include <cstdint>

#include "Core/PassPlan.h"

namespace hbao::core {

enum class TargetFormat : uint32_t {
    R16F,
    R32F,
    RG16F,
    RG32F,
    RGBA16F,
};
uint32_t BytesPerTexel(TargetFormat format);
uint32_t ChannelCount(TargetFormat format);

enum class TargetId : uint32_t {
    ViewDepth,   // LinearizeDepth -> everything after; the first depth layer's
    SliceDepth,  // LinearizeDepth -> CoarseAO; 16 slices, a channel per depth layer
    Normals,     // ReconstructNormals -> CoarseAO, DebugNormals
    SliceAO,     // CoarseAO -> ReinterleaveAO or the blur (none when CoarseAO writes the output)
    AO,          // ReinterleaveAO -> BlurX or Composite
    BlurredX,    // BlurX -> BlurY
    FinalAO,     // BlurY -> Composite
};
const char* TargetName(TargetId id);
// Whether the target is an array (per-layer or per-slice), even when it has one layer: the
// shaders read and write it as an array.
bool IsLayered(TargetId id);

struct InternalTarget {
    TargetId id;
    TargetFormat format;
    uint32_t width, height, layers;
    // Saturates at UINT64_MAX: a size no device can hold must not wrap round to a small one.
    uint64_t Bytes() const;
};

struct TargetLayout {
    static constexpr uint32_t kMaxTargets = 8;
    InternalTarget targets[kMaxTargets];
    uint32_t count = 0;
    uint64_t totalBytes = 0;

    const InternalTarget* Find(TargetId id) const;
};

// View depths are FP32 (normal reconstruction and the blur read them at full precision); the
// sampled slice depths follow DepthStorage; normals are RGBA16F and AO R16F, both well inside the
// 1/255 the backends must match the reference to.
TargetLayout BuildTargetLayout(const PassPlan& plan);

// What a device can create, each limit with the name its API gives it. maxBytes 0: no portable
// query (GL), only a byte count that overflows is refused.
struct TargetLimits {
    uint32_t maxDimension;
    const char* maxDimensionName;  // "maxImageDimension2D", "GL_MAX_TEXTURE_SIZE"
    uint32_t maxLayers;
    const char* maxLayersName;
    uint64_t maxBytes;
    const char* maxBytesName;
};

// Checks, before anything is created, that every target of the layout fits the device's limits
// and that the targets and `tileBytes` of tile buffer fit its memory: a driver asked for more may
// crash rather than fail. InvalidViewportDimensions names the target, its size and the limit;
// MemoryAllocationFailed the bytes and the memory.
Result CheckTargetLimits(const TargetLayout& layout, uint64_t tileBytes,
                         const TargetLimits& limits);

// The same targets in the same order: a backend's kept set serves this layout.
bool SameTargets(const TargetLayout& a, const TargetLayout& b);

}  // namespace hbao::core

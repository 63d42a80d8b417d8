#include "Core/PassPlan.h"

#include <algorithm>
#include <limits>

#include "Core/ResultBuilder.h"
#include "HBAOShared.h"

static_assert(HBAO_TILE_SIZE % HBAO_LINEARIZE_GROUP_X == 0 &&
                  HBAO_TILE_SIZE % HBAO_LINEARIZE_GROUP_Y == 0,
              "LinearizeDepth: each group must lie inside one tile");
static_assert(HBAO_LINEARIZE_GROUP_X * HBAO_LINEARIZE_GROUP_Y <= HBAO_GROUP_SIZE * HBAO_GROUP_SIZE,
              "CheckWorkgroupLimits counts the largest group as HBAO_GROUP_SIZE squared");
static_assert(HBAO_SLICE_COUNT % HBAO_COARSE_GROUP_SLICES == 0, "CoarseAO: whole groups of slices");

namespace hbao::core {

const char* PassName(PassKind kind) {
    switch (kind) {
        case PassKind::LinearizeDepth:
            return "LinearizeDepth";
        case PassKind::ReconstructNormals:
            return "ReconstructNormals";
        case PassKind::CoarseAO:
            return "CoarseAO";
        case PassKind::ReinterleaveAO:
            return "ReinterleaveAO";
        case PassKind::BlurX:
            return "BlurX";
        case PassKind::BlurY:
            return "BlurY";
        case PassKind::BlurXY:
            return "BlurXY";
        case PassKind::DebugNormals:
            return "DebugNormals";
        case PassKind::Composite:
            return "Composite";
    }
    return "Unknown";
}

bool PassPlan::Contains(PassKind kind) const {
    return Find(kind) != nullptr;
}

const PlannedPass* PassPlan::Find(PassKind kind) const {
    for (uint32_t i = 0; i < count; ++i)
        if (passes[i].kind == kind) return &passes[i];
    return nullptr;
}

uint32_t TileGrid::Count() const {
    const uint64_t count = uint64_t{x} * y;
    return static_cast<uint32_t>(std::min<uint64_t>(count, std::numeric_limits<uint32_t>::max()));
}

uint64_t TileBufferBytes(uint32_t tileCount) {
    return (uint64_t{2} * tileCount + HBAO_COVERAGE_WORDS) * sizeof(uint32_t);
}

TileGrid TileGridFor(uint32_t width, uint32_t height) {
    return TileGrid{DivideRoundingUp(width, HBAO_TILE_SIZE),
                    DivideRoundingUp(height, HBAO_TILE_SIZE)};
}

PassPlan BuildPassPlan(const FeatureSwitches& features, uint32_t width, uint32_t height) {
    PassPlan plan;
    plan.features = features;
    // A debug view reads no second layer.
    if (features.renderMask != RenderMask::AmbientOcclusion) plan.features.dualLayer = false;
    plan.width = width;
    plan.height = height;
    const uint32_t quarterWidth = DivideRoundingUp(width, 4);
    const uint32_t quarterHeight = DivideRoundingUp(height, 4);
    // The slices' extent, 4 x a quarter size, is 2^32 for the three largest sides a uint32_t
    // holds: it saturates there.
    const auto slicesExtent = [](uint32_t quarter) {
        return static_cast<uint32_t>(
            std::min<uint64_t>(uint64_t{4} * quarter, std::numeric_limits<uint32_t>::max()));
    };
    auto add = [&plan](PassKind kind, uint32_t w, uint32_t h, uint32_t layers) {
        // Per-slice passes: 8x8 texels (one tile) of HBAO_COARSE_GROUP_SLICES slices a group;
        // LinearizeDepth its own shape (HBAOShared.h says why); the rest HBAO_GROUP_SIZE squares.
        const bool perSlice = layers > 1;
        uint32_t across = perSlice ? HBAO_TILE_SIZE / 4 : HBAO_GROUP_SIZE, down = across;
        if (kind == PassKind::LinearizeDepth) {
            across = HBAO_LINEARIZE_GROUP_X;
            down = HBAO_LINEARIZE_GROUP_Y;
        }
        const uint32_t depth = perSlice ? HBAO_COARSE_GROUP_SLICES : 1;
        plan.passes[plan.count++] = PlannedPass{
            kind,  w,
            h,     layers,
            false, {DivideRoundingUp(w, across), DivideRoundingUp(h, down), layers / depth}};
    };

    // Compute writes storage images with overwrite or multiply (multisampled ones where the
    // backend can); a graphics pass does the rest (debug views always overwrite, so only MSAA
    // can send them there).
    const bool customBlend = features.renderMask == RenderMask::AmbientOcclusion &&
                             features.blendMode == BlendMode::Custom;
    const bool msaaByGraphics =
        features.outputSampleCount > 1 && !features.computeWritesMultisampledOutput;
    const bool composite = customBlend || msaaByGraphics || !features.computeWritesOutput;
    const bool reconstruct = !features.inputNormals;
    if (features.renderMask != RenderMask::AmbientOcclusion) {
        // A debug view needs the normals and nothing after them; given normals need no depth.
        if (reconstruct) {
            add(PassKind::LinearizeDepth, width, height, 1);
            add(PassKind::ReconstructNormals, width, height, 1);
        }
        add(PassKind::DebugNormals, width, height, 1);
    } else {
        // LinearizeDepth also writes the 16 slices (the deinterleave is fused into it), so it runs
        // over the slices' whole extent: 4 x the quarter-resolution size.
        add(PassKind::LinearizeDepth, slicesExtent(quarterWidth), slicesExtent(quarterHeight), 1);
        // CoarseAO rebuilds each normal from the view depths itself: no normal pass or target.
        add(PassKind::CoarseAO, quarterWidth, quarterHeight, 16);
        if (features.blurRadius > 0) {
            // The blur reads the slices itself: reinterleaving is only a pass when nothing blurs.
            if (features.fusedBlur) {
                add(PassKind::BlurXY, width, height, 1);
            } else {
                add(PassKind::BlurX, width, height, 1);
                add(PassKind::BlurY, width, height, 1);
            }
        } else if (composite || !features.computePasses) {
            add(PassKind::ReinterleaveAO, width, height, 1);
        }
        // Otherwise a compute CoarseAO writes the output itself, each slice texel at its pixel:
        // one full-resolution pass and the slice AO target fewer (ReinterleaveAO was 13 % of
        // the unblurred frame at 960x540 on an NVIDIA H100).
    }
    if (composite) add(PassKind::Composite, width, height, 1);
    plan.passes[plan.count - 1].writesOutput = true;
    if (plan.Contains(PassKind::CoarseAO) && features.classifiesTiles)
        plan.tileCount = TileGridFor(width, height).Count();
    return plan;
}

Result CheckWorkgroupLimits(uint32_t maxInvocations, const uint32_t (&maxSize)[3]) {
    constexpr uint32_t kFull = HBAO_GROUP_SIZE, kSlices = HBAO_COARSE_GROUP_SLICES;
    constexpr uint32_t kInvocations = std::max(kFull * kFull, 8u * 8u * kSlices);
    if (maxInvocations < kInvocations) {
        return Fail(Status::MissingDeviceFeature,
                    "maxComputeWorkGroupInvocations = %u; the shaders' workgroups need %u",
                    maxInvocations, kInvocations);
    }
    const uint32_t needed[3] = {std::max(kFull, uint32_t{HBAO_LINEARIZE_GROUP_X}), kFull, kSlices};
    for (int axis = 0; axis < 3; ++axis) {
        if (maxSize[axis] < needed[axis]) {
            return Fail(Status::MissingDeviceFeature,
                        "maxComputeWorkGroupSize[%d] = %u; the shaders' workgroups need %u", axis,
                        maxSize[axis], needed[axis]);
        }
    }
    return Success();
}

}  // namespace hbao::core

#include "Core/PassPlan.h"

#include <algorithm>
#include <limits>

#include "Core/ResultBuilder.h"
#include "HBAOShared.h"

static_assert(HBAO_TILE_SIZE % HBAO_LINEARIZE_GROUP_X == 0 &&
                  HBAO_TILE_SIZE % HBAO_LINEARIZE_GROUP_Y == 0,
              "LinearizeDepth: each group must lie inside one tile");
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

WorkgroupShape WorkgroupShapeOf(PassKind kind) {
    switch (kind) {
        case PassKind::LinearizeDepth:
            return {HBAO_LINEARIZE_GROUP_X, HBAO_LINEARIZE_GROUP_Y, 1};
        case PassKind::CoarseAO:
            // 8x8 texels, one tile, of HBAO_COARSE_GROUP_SLICES slices.
            return {HBAO_TILE_SIZE / 4, HBAO_TILE_SIZE / 4, HBAO_COARSE_GROUP_SLICES};
        case PassKind::BlurX:
        case PassKind::BlurY:
        case PassKind::BlurXY:
            return {HBAO_BLUR_GROUP_X, HBAO_BLUR_GROUP_Y, 1};
        case PassKind::ReconstructNormals:
        case PassKind::ReinterleaveAO:
        case PassKind::DebugNormals:
        case PassKind::Composite:
            break;
    }
    return {HBAO_GROUP_SIZE, HBAO_GROUP_SIZE, 1};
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
        const WorkgroupShape g = WorkgroupShapeOf(kind);
        plan.passes[plan.count++] = PlannedPass{
            kind,   w,     h,
            layers, false, {DivideRoundingUp(w, g.x), DivideRoundingUp(h, g.y), layers / g.z}};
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
    uint32_t invocations = 0, needed[3] = {0, 0, 0};
    for (uint32_t k = 0; k <= static_cast<uint32_t>(PassKind::Composite); ++k) {
        const WorkgroupShape g = WorkgroupShapeOf(static_cast<PassKind>(k));
        invocations = std::max(invocations, g.x * g.y * g.z);
        needed[0] = std::max(needed[0], g.x);
        needed[1] = std::max(needed[1], g.y);
        needed[2] = std::max(needed[2], g.z);
    }
    if (maxInvocations < invocations) {
        return Fail(Status::MissingDeviceFeature,
                    "maxComputeWorkGroupInvocations = %u; the shaders' workgroups need %u",
                    maxInvocations, invocations);
    }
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

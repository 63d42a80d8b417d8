// The pass plan holds exactly the passes a frame needs.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "Core/PassPlan.h"
#include "Core/TargetLayout.h"
#include "HBAOShared.h"

namespace hbao {
namespace {

using core::PassKind;
using core::TargetId;

std::vector<PassKind> Kinds(const core::PassPlan& plan) {
    std::vector<PassKind> kinds;
    for (uint32_t i = 0; i < plan.count; ++i)
        kinds.push_back(plan.passes[i].kind);
    return kinds;
}

core::FeatureSwitches Defaults() {
    core::FeatureSwitches f;
    f.blurRadius = 4;
    return f;
}

TEST(PassPlan, DefaultFrameRunsTheWholeChain) {
    const auto plan = core::BuildPassPlan(Defaults(), 641, 359);
    EXPECT_EQ(Kinds(plan), (std::vector<PassKind>{PassKind::LinearizeDepth, PassKind::CoarseAO,
                                                  PassKind::BlurX, PassKind::BlurY}));
    EXPECT_EQ(plan.Find(PassKind::LinearizeDepth)->width, 644u) << "the slices' whole extent";
    const core::PlannedPass* coarse = plan.Find(PassKind::CoarseAO);
    ASSERT_NE(coarse, nullptr);
    EXPECT_EQ(coarse->width, 161u);
    EXPECT_EQ(coarse->height, 90u);
    EXPECT_EQ(coarse->layers, 16u);
    // Workgroups: CoarseAO's cover one 32x32 tile of HBAO_COARSE_GROUP_SLICES slices each (the
    // per-tile skip reads its tile from the group's x, y); the blur's cover HBAO_BLUR_GROUP_X x
    // HBAO_BLUR_GROUP_Y pixels, enough groups for every thread.
    EXPECT_EQ(coarse->groups[0], 21u) << "ceil(161 / 8)";
    EXPECT_EQ(coarse->groups[1], 12u) << "ceil(90 / 8)";
    EXPECT_EQ(coarse->groups[2], 16u / HBAO_COARSE_GROUP_SLICES);
    const core::PlannedPass* blurX = plan.Find(PassKind::BlurX);
    ASSERT_NE(blurX, nullptr);
    EXPECT_EQ(blurX->groups[0], (641u + HBAO_BLUR_GROUP_X - 1) / HBAO_BLUR_GROUP_X);
    EXPECT_EQ(blurX->groups[1], (359u + HBAO_BLUR_GROUP_Y - 1) / HBAO_BLUR_GROUP_Y);
    EXPECT_EQ(blurX->groups[2], 1u);
    EXPECT_EQ(plan.Find(PassKind::LinearizeDepth)->groups[0],
              (644u + HBAO_LINEARIZE_GROUP_X - 1) / HBAO_LINEARIZE_GROUP_X);
    EXPECT_EQ(plan.Find(PassKind::LinearizeDepth)->groups[1],
              (360u + HBAO_LINEARIZE_GROUP_Y - 1) / HBAO_LINEARIZE_GROUP_Y);
    EXPECT_TRUE(plan.passes[plan.count - 1].writesOutput);
    for (uint32_t i = 0; i + 1 < plan.count; ++i)
        EXPECT_FALSE(plan.passes[i].writesOutput);
}

// A fused blur is one pass that writes the output, with no x-blurred target between two passes;
// with a composite after it, it writes the AO the composite reads.
TEST(PassPlan, FusedBlurIsOnePassWithoutTheIntermediateTarget) {
    core::FeatureSwitches f = Defaults();
    f.fusedBlur = true;
    const auto plan = core::BuildPassPlan(f, 641, 359);
    EXPECT_EQ(Kinds(plan), (std::vector<PassKind>{PassKind::LinearizeDepth, PassKind::CoarseAO,
                                                  PassKind::BlurXY}));
    EXPECT_TRUE(plan.Find(PassKind::BlurXY)->writesOutput);
    const core::TargetLayout layout = core::BuildTargetLayout(plan);
    EXPECT_EQ(layout.Find(core::TargetId::BlurredX), nullptr);
    EXPECT_EQ(layout.Find(core::TargetId::FinalAO), nullptr);
    const core::TargetLayout twoPasses =
        core::BuildTargetLayout(core::BuildPassPlan(Defaults(), 641, 359));
    EXPECT_NE(twoPasses.Find(core::TargetId::BlurredX), nullptr);
    EXPECT_LT(layout.totalBytes, twoPasses.totalBytes);

    f.blendMode = BlendMode::Custom;
    const auto composite = core::BuildPassPlan(f, 641, 359);
    EXPECT_EQ(Kinds(composite), (std::vector<PassKind>{PassKind::LinearizeDepth, PassKind::CoarseAO,
                                                       PassKind::BlurXY, PassKind::Composite}));
    EXPECT_FALSE(composite.Find(PassKind::BlurXY)->writesOutput);
    EXPECT_NE(core::BuildTargetLayout(composite).Find(core::TargetId::FinalAO), nullptr);
}

// Sides up to UINT32_MAX, which an application may pass before the device's limits refuse them:
// the plan's sizes, workgroups and tile count round up or saturate, never wrap round to small ones.
TEST(PassPlan, HugeViewportsSaturateRatherThanWrap) {
    constexpr uint32_t kMax = std::numeric_limits<uint32_t>::max();
    const auto plan = core::BuildPassPlan(Defaults(), kMax, kMax);
    const core::PlannedPass* coarse = plan.Find(PassKind::CoarseAO);
    ASSERT_NE(coarse, nullptr);
    EXPECT_EQ(coarse->width, 1u << 30) << "ceil(UINT32_MAX / 4)";
    EXPECT_EQ(coarse->groups[0], 1u << 27) << "ceil(2^30 / 8)";
    for (uint32_t i = 0; i < plan.count; ++i) {
        const core::PlannedPass& pass = plan.passes[i];
        const core::WorkgroupShape g = core::WorkgroupShapeOf(pass.kind);
        EXPECT_GE(uint64_t{pass.groups[0]} * g.x, pass.width) << core::PassName(pass.kind);
        EXPECT_GE(uint64_t{pass.groups[1]} * g.y, pass.height) << core::PassName(pass.kind);
    }
    EXPECT_EQ(plan.Find(PassKind::LinearizeDepth)->width, kMax) << "4 * 2^30, saturated";
    EXPECT_EQ(plan.tileCount, kMax);
    // Sides far from UINT32_MAX whose grid has more tiles than 32 bits count.
    EXPECT_EQ(core::BuildPassPlan(Defaults(), 1763605287, 969226722).tileCount, kMax)
        << "55112666 x 30288336 tiles";
}

// Without a blur a compute CoarseAO writes the output itself: no ReinterleaveAO and no slice AO
// target. ReinterleaveAO stays where something else needs full-resolution AO: the graphics
// composite (it then writes the AO target the composite reads) and the fragment path, whose
// CoarseAO draws each slice into its own layer.
TEST(PassPlan, NoBlurPassesWhenBlurIsOff) {
    core::FeatureSwitches f = Defaults();
    f.blurRadius = 0;
    const auto plan = core::BuildPassPlan(f, 64, 64);
    EXPECT_FALSE(plan.Contains(PassKind::BlurX));
    EXPECT_FALSE(plan.Contains(PassKind::BlurY));
    EXPECT_FALSE(plan.Contains(PassKind::BlurXY));
    EXPECT_FALSE(plan.Contains(PassKind::ReinterleaveAO));
    ASSERT_EQ(plan.count, 2u);
    EXPECT_EQ(plan.passes[1].kind, PassKind::CoarseAO);
    EXPECT_TRUE(plan.passes[1].writesOutput);
    const core::TargetLayout layout = core::BuildTargetLayout(plan);
    EXPECT_EQ(layout.Find(TargetId::SliceAO), nullptr);
    EXPECT_EQ(layout.Find(TargetId::AO), nullptr);

    core::FeatureSwitches custom = f;
    custom.blendMode = BlendMode::Custom;
    const auto composited = core::BuildPassPlan(custom, 64, 64);
    ASSERT_NE(composited.Find(PassKind::ReinterleaveAO), nullptr);
    EXPECT_FALSE(composited.Find(PassKind::CoarseAO)->writesOutput);
    EXPECT_FALSE(composited.Find(PassKind::ReinterleaveAO)->writesOutput);
    EXPECT_TRUE(composited.Find(PassKind::Composite)->writesOutput);
    const core::TargetLayout compositedLayout = core::BuildTargetLayout(composited);
    EXPECT_NE(compositedLayout.Find(TargetId::SliceAO), nullptr);
    EXPECT_NE(compositedLayout.Find(TargetId::AO), nullptr);

    core::FeatureSwitches fragment = f;
    fragment.computePasses = false;
    fragment.classifiesTiles = false;
    const auto drawn = core::BuildPassPlan(fragment, 64, 64);
    ASSERT_NE(drawn.Find(PassKind::ReinterleaveAO), nullptr);
    EXPECT_FALSE(drawn.Find(PassKind::CoarseAO)->writesOutput);
    EXPECT_TRUE(drawn.Find(PassKind::ReinterleaveAO)->writesOutput);
    EXPECT_NE(core::BuildTargetLayout(drawn).Find(TargetId::SliceAO), nullptr);
}

// Given normals are decoded inline by the passes that read them: no normal pass, no target.
TEST(PassPlan, InputNormalsNeedNoNormalPass) {
    core::FeatureSwitches f = Defaults();
    f.inputNormals = true;
    const auto plan = core::BuildPassPlan(f, 64, 64);
    EXPECT_FALSE(plan.Contains(PassKind::ReconstructNormals));
    EXPECT_EQ(plan.count, 4u);
    f.renderMask = RenderMask::DebugNormals;
    EXPECT_EQ(Kinds(core::BuildPassPlan(f, 64, 64)),
              (std::vector<PassKind>{PassKind::DebugNormals}));
}

TEST(PassPlan, DebugViewsStopAfterTheNormals) {
    core::FeatureSwitches f = Defaults();
    f.renderMask = RenderMask::DebugNormalY;
    const auto plan = core::BuildPassPlan(f, 64, 64);
    EXPECT_EQ(Kinds(plan),
              (std::vector<PassKind>{PassKind::LinearizeDepth, PassKind::ReconstructNormals,
                                     PassKind::DebugNormals}));
    f.blendMode = BlendMode::Custom;  // debug views overwrite: no composite for a custom blend
    EXPECT_FALSE(core::BuildPassPlan(f, 64, 64).Contains(PassKind::Composite));
    f.outputSampleCount = 4;
    EXPECT_TRUE(core::BuildPassPlan(f, 64, 64).Contains(PassKind::Composite));
}

TEST(PassPlan, CompositeOnlyForCustomBlendOrMultisampledOutput) {
    core::FeatureSwitches f = Defaults();
    f.blendMode = BlendMode::MultiplyRGB;
    EXPECT_FALSE(core::BuildPassPlan(f, 64, 64).Contains(PassKind::Composite));
    f.blendMode = BlendMode::Custom;
    auto plan = core::BuildPassPlan(f, 64, 64);
    EXPECT_TRUE(plan.Contains(PassKind::Composite));
    EXPECT_TRUE(plan.Find(PassKind::Composite)->writesOutput);
    EXPECT_FALSE(plan.Find(PassKind::BlurY)->writesOutput);
    f.blendMode = BlendMode::OverwriteRGB;
    f.outputSampleCount = 8;
    EXPECT_TRUE(core::BuildPassPlan(f, 64, 64).Contains(PassKind::Composite));
    f.computeWritesMultisampledOutput = true;  // the backend writes every sample itself
    EXPECT_FALSE(core::BuildPassPlan(f, 64, 64).Contains(PassKind::Composite));
}

TEST(PassPlan, EveryPassHasAName) {
    for (uint32_t k = 0; k <= static_cast<uint32_t>(PassKind::Composite); ++k)
        EXPECT_STRNE(core::PassName(static_cast<PassKind>(k)), "Unknown");
}

// A device whose compute limits are under the shaders' workgroups is refused naming the limit;
// one at the limits is accepted.
TEST(PassPlan, WorkgroupLimitsNameTheOneThatIsShort) {
    const uint32_t invocations =
        std::max({HBAO_GROUP_SIZE * HBAO_GROUP_SIZE, 8 * 8 * HBAO_COARSE_GROUP_SLICES,
                  HBAO_BLUR_GROUP_X * HBAO_BLUR_GROUP_Y});
    // LinearizeDepth's groups are the widest, the blur's the tallest.
    const uint32_t enough[3] = {std::max(HBAO_GROUP_SIZE, HBAO_LINEARIZE_GROUP_X),
                                std::max(HBAO_GROUP_SIZE, HBAO_BLUR_GROUP_Y),
                                HBAO_COARSE_GROUP_SLICES};
    EXPECT_TRUE(core::CheckWorkgroupLimits(invocations, enough).Ok());

    Result r = core::CheckWorkgroupLimits(128, enough);
    EXPECT_EQ(r.status, Status::MissingDeviceFeature);
    EXPECT_NE(std::string(r.detail).find("maxComputeWorkGroupInvocations = 128"), std::string::npos)
        << r.detail;
    for (int axis = 0; axis < 3; ++axis) {
        uint32_t size[3] = {enough[0], enough[1], enough[2]};
        size[axis] -= 1;
        r = core::CheckWorkgroupLimits(invocations, size);
        EXPECT_EQ(r.status, Status::MissingDeviceFeature) << axis;
        EXPECT_NE(
            std::string(r.detail).find("maxComputeWorkGroupSize[" + std::to_string(axis) + "]"),
            std::string::npos)
            << r.detail;
    }
}

}  // namespace
}  // namespace hbao

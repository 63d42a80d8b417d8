// The pass plan holds exactly the passes a frame needs.
#include <gtest/gtest.h>

#include <vector>

#include "Core/PassPlan.h"

namespace hbao {
namespace {

using core::PassKind;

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
    EXPECT_TRUE(plan.passes[plan.count - 1].writesOutput);
    for (uint32_t i = 0; i + 1 < plan.count; ++i)
        EXPECT_FALSE(plan.passes[i].writesOutput);
}

TEST(PassPlan, NoBlurPassesWhenBlurIsOff) {
    core::FeatureSwitches f = Defaults();
    f.blurRadius = 0;
    const auto plan = core::BuildPassPlan(f, 64, 64);
    EXPECT_FALSE(plan.Contains(PassKind::BlurX));
    EXPECT_FALSE(plan.Contains(PassKind::BlurY));
    EXPECT_TRUE(plan.Find(PassKind::ReinterleaveAO)->writesOutput);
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

}  // namespace
}  // namespace hbao

// The internal targets: only what the plan reads, and the memory that adds up to.
#include <gtest/gtest.h>

#include <string>

#include "Core/TargetLayout.h"

namespace hbao {
namespace {

using core::TargetId;

core::TargetLayout Layout(core::FeatureSwitches f, uint32_t w = 1920, uint32_t h = 1080) {
    return core::BuildTargetLayout(core::BuildPassPlan(f, w, h));
}

core::FeatureSwitches Defaults() {
    core::FeatureSwitches f;
    f.blurRadius = 4;
    return f;
}

// 1920x1080, FP16, blur on, one layer, normals reconstructed: by hand,
// view depth 1920*1080*4 + slice depth 480*270*16*2 + slice AO 480*270*16*2 + blurred
// 1920*1080*2 = 8294400 + 4147200 + 4147200 + 4147200 = 20736000 bytes (the original reports up to
// 46 MB for this case). CoarseAO rebuilds normals inline and BlurX reads the slices: no normal or
// full-res AO target.
TEST(TargetLayout, DefaultFullHdMemoryAddsUp) {
    const core::TargetLayout layout = Layout(Defaults());
    EXPECT_EQ(layout.totalBytes, 20736000u);
    EXPECT_EQ(layout.count, 4u);
    RecordProperty("default_1080p_bytes", std::to_string(layout.totalBytes));
    const core::InternalTarget* slices = layout.Find(TargetId::SliceDepth);
    ASSERT_NE(slices, nullptr);
    EXPECT_EQ(slices->width, 480u);
    EXPECT_EQ(slices->layers, 16u);
    EXPECT_EQ(slices->format, core::TargetFormat::R16F);
}

TEST(TargetLayout, NothingForFeaturesThatAreOff) {
    core::FeatureSwitches f = Defaults();
    f.inputNormals = true;  // the original allocated a normal target anyway
    EXPECT_EQ(Layout(f).Find(TargetId::Normals), nullptr);
    f.blurRadius = 0;  // reinterleave writes the output: no full-res AO at all
    const core::TargetLayout noBlur = Layout(f);
    EXPECT_EQ(noBlur.Find(TargetId::AO), nullptr);
    EXPECT_EQ(noBlur.Find(TargetId::BlurredX), nullptr);
    EXPECT_EQ(noBlur.Find(TargetId::ViewDepth)->layers, 1u) << "no second layer when off";
}

TEST(TargetLayout, DualLayerAndFP32DoubleWhatTheyTouch) {
    core::FeatureSwitches f = Defaults();
    const uint64_t base = Layout(f).Find(TargetId::SliceDepth)->Bytes();
    f.dualLayer = true;
    EXPECT_EQ(Layout(f).Find(TargetId::SliceDepth)->Bytes(), 2 * base);
    EXPECT_EQ(Layout(f).Find(TargetId::SliceDepth)->layers, 16u) << "the second layer is a channel";
    EXPECT_EQ(Layout(f).Find(TargetId::SliceDepth)->format, core::TargetFormat::RG16F);
    EXPECT_EQ(Layout(f).Find(TargetId::ViewDepth)->layers, 1u) << "nothing reads a second";
    f.fp16Depth = false;
    EXPECT_EQ(Layout(f).Find(TargetId::SliceDepth)->Bytes(), 4 * base);
}

TEST(TargetLayout, CompositeNeedsTheFinalAOKept) {
    core::FeatureSwitches f = Defaults();
    EXPECT_EQ(Layout(f).Find(TargetId::AO), nullptr) << "BlurX reads the slices";
    f.blendMode = BlendMode::Custom;
    EXPECT_NE(Layout(f).Find(TargetId::FinalAO), nullptr);
    f.blurRadius = 0;
    EXPECT_NE(Layout(f).Find(TargetId::AO), nullptr);
    EXPECT_EQ(Layout(f).Find(TargetId::FinalAO), nullptr);
}

TEST(TargetLayout, DebugViewsKeepOnlyDepthAndNormals) {
    core::FeatureSwitches f = Defaults();
    f.renderMask = RenderMask::DebugNormals;
    const core::TargetLayout layout = Layout(f, 64, 64);
    EXPECT_EQ(layout.count, 2u);
    EXPECT_NE(layout.Find(TargetId::Normals), nullptr);
    f.inputNormals = true;
    EXPECT_EQ(Layout(f, 64, 64).count, 0u) << "given normals are decoded straight to the output";
}

TEST(TargetLayout, OddSizesRoundTheSlicesUp) {
    const core::TargetLayout layout = Layout(Defaults(), 641, 359);
    const core::InternalTarget* slices = layout.Find(TargetId::SliceAO);
    ASSERT_NE(slices, nullptr);
    EXPECT_EQ(slices->width, 161u);
    EXPECT_EQ(slices->height, 90u);
    for (uint32_t id = 0; id <= static_cast<uint32_t>(TargetId::FinalAO); ++id)
        EXPECT_STRNE(core::TargetName(static_cast<TargetId>(id)), "Unknown");
}

}  // namespace
}  // namespace hbao

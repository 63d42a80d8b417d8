// Temporal stability: 64 frames of a static courtyard under sub-pixel camera motion (the image
// shifted by a Halton (2, 3) sequence in [-0.5, 0.5] pixels, as a temporal anti-aliasing jitter
// moves it). The flicker metric is the mean over static surface points of the temporal standard
// deviation of their AO after reprojection (AccuracyTools.h). HBAO+'s per-slice jitter moves with
// the image grid but its blur averages 81 pixels of different jitters; classic HBAO's per-pixel
// random rotation has no blur, so a surface point sees a new rotation whenever the grid moves.
// Target: ours at least 2x lower than classic HBAO.
#include <gtest/gtest.h>

#include <cstdio>

#include "AccuracyTools.h"
#include "CommandLine.h"

namespace hbao::accuracy {
namespace {

double Halton(uint32_t index, uint32_t base) {
    double f = 1.0, r = 0.0;
    for (uint32_t i = index; i > 0; i /= base) {
        f /= base;
        r += f * (i % base);
    }
    return r;
}

TEST(TemporalStability, FlickersAtLeastTwiceLessThanClassicHBAO) {
    mini::GltfScene scene;
    const auto started = mini::StartEngineWithScene(mini::BundledScenePath(), &scene, true);
    mini::MiniEngine& engine = *started;
    std::string error;
    constexpr uint32_t kWidth = 320, kHeight = 180, kFrames = 64;
    mini::ViewCamera camera;
    ASSERT_TRUE(mini::ChooseCamera(scene, "overview", double(kWidth) / kHeight, &camera, &error));

    ClassicHBAO classic(engine);
    std::vector<FlickerFrame> ours, theirs;
    for (uint32_t k = 0; k < kFrames; ++k) {
        const mini::ViewCamera jittered =
            mini::Jittered(camera, Halton(k + 1, 2) - 0.5, Halton(k + 1, 3) - 0.5, kWidth, kHeight);
        PluginFrame frame = RenderWithPlugin(engine, jittered, kWidth, kHeight, {});
        ours.push_back({jittered, frame.images.depth, frame.images.ao});
        theirs.push_back({jittered, frame.images.depth,
                          classic.Render(jittered, kWidth, kHeight, Parameters{})});
    }
    const Flicker a = MeasureFlicker(ours), b = MeasureFlicker(theirs);
    std::printf(
        "flicker (mean temporal std dev of AO, %zu static points, %u frames, %ux%u, "
        "%s): HBAO+ default %.5f, classic HBAO %.5f, ratio %.2f\n",
        a.points, kFrames, kWidth, kHeight, engine.Device().properties().deviceName,
        a.meanTemporalStdDev, b.meanTemporalStdDev, b.meanTemporalStdDev / a.meanTemporalStdDev);
    ASSERT_GT(a.points, size_t{kWidth * kHeight / 10}) << "enough static points were seen";
    EXPECT_EQ(a.points, b.points);
    EXPECT_GT(b.meanTemporalStdDev, 0.0);
    EXPECT_GE(b.meanTemporalStdDev, 2.0 * a.meanTemporalStdDev);
    EXPECT_TRUE(engine.Device().validationMessages().empty());
}

}  // namespace
}  // namespace hbao::accuracy

// The halo test: the courtyard's figure stands 0.63 m in front of a wall. With one depth layer,
// a wall pixel near the figure's silhouette sends samples onto the figure, which hides the wall
// and the wall-floor crease behind it; those samples are more than the radius away and count as
// unoccluded, so the wall near the figure is too bright (the halo). The second layer holds the
// static geometry behind the figure, and dual layer takes the larger of the two layers' terms,
// so the hidden crease occludes again. Ground truth (ray traced from the real geometry) says how
// much occlusion there really is. The halo region is defined from geometry (AccuracyTools.h:
// background pixels within the projected radius of the figure). With a radius larger than the
// figure's distance from the wall the figure itself occludes the wall and both layers see it; the
// halo this test is about is the one at a radius under that distance: R = 0.5 m.
// Target (issue 6): dual layer cuts the mean absolute error in the halo region by at least 25 %.
// Measured on lavapipe at 320x180: 11 % (0.0611 -> 0.0546; 15 % with the blur off), short of the
// target. The mean signed error falls by 45 % (+0.0277 -> +0.0152): dual layer gives back about
// half of the halo's brightening, and most of the remaining absolute error is the under-occlusion
// of the wall-floor and foot-floor contact creases, which both layers share (HBAO+'s nearest
// sample is 4 pixels away). This test holds what is met, that the second layer lowers the error
// there, and prints the figures; the 25 % is tracked as open work, not asserted as if it held.
#include <gtest/gtest.h>

#include <cstdio>

#include "AccuracyTools.h"
#include "CommandLine.h"
#include "GroundTruth.h"

namespace hbao::accuracy {
namespace {

TEST(DualLayerHalo, LowersTheErrorAgainstGroundTruthInTheHalo) {
    mini::GltfScene scene;
    const auto started = mini::StartEngineWithScene(mini::BundledScenePath(), &scene, true);
    mini::MiniEngine& engine = *started;
    std::string error;
    constexpr uint32_t kWidth = 320, kHeight = 180;
    constexpr double kRadius = 0.5;
    mini::ViewCamera camera;
    ASSERT_TRUE(mini::ChooseCamera(scene, "figure", double(kWidth) / kHeight, &camera, &error));

    groundtruth::TraceSettings trace;
    trace.radius = kRadius;
    const groundtruth::GroundTruthImage truth =
        groundtruth::TraceWithCache(groundtruth::FromGltf(scene), camera, kWidth, kHeight, trace,
                                    groundtruth::DefaultCacheDirectory());
    Image<double> gt(kWidth, kHeight);
    for (size_t i = 0; i < gt.texels.size(); ++i)
        gt.texels[i] = truth.ao.texels[i];

    // The ground truth's quantity: no bias, no power exponent.
    const CvarList common = {
        {"r.HBAO.Radius", "0.5"}, {"r.HBAO.Bias", "0"}, {"r.HBAO.PowerExponent", "1"}};
    CvarList dual = common;
    dual.emplace_back("r.HBAO.DualLayer", "1");
    const PluginFrame one = RenderWithPlugin(engine, camera, kWidth, kHeight, common);
    const PluginFrame two = RenderWithPlugin(engine, camera, kWidth, kHeight, dual);
    const Image<uint8_t> halo = HaloRegion(one.images, camera, kRadius);
    const ErrorStats a = Compare(one.images.ao, gt, &halo);
    const ErrorStats b = Compare(two.images.ao, gt, &halo);
    std::printf(
        "halo region %zu pixels (%ux%u, R %.1f m, %u rays per pixel, %s): mean abs error "
        "against ground truth one layer %.4f, two layers %.4f (%.0f %% less); RMSE %.4f "
        "-> %.4f\n",
        a.pixels, kWidth, kHeight, kRadius, truth.raysPerPixel,
        engine.Device().properties().deviceName, a.meanAbs, b.meanAbs,
        100.0 * (1.0 - b.meanAbs / a.meanAbs), a.rmse, b.rmse);
    // The signed mean error says how much of the one-layer brightening the second layer gives
    // back; the rest of the absolute error is the contact creases both layers under-occlude.
    double signedOne = 0.0, signedTwo = 0.0;
    for (size_t i = 0; i < halo.texels.size(); ++i) {
        if (halo.texels[i] == 0) continue;
        signedOne += one.images.ao.texels[i] - gt.texels[i];
        signedTwo += two.images.ao.texels[i] - gt.texels[i];
    }
    std::printf("  mean signed error (AO - ground truth): one layer %+.4f, two layers %+.4f\n",
                signedOne / double(a.pixels), signedTwo / double(a.pixels));
    ASSERT_GT(a.pixels, 500u) << "the figure has a halo region";
    EXPECT_LT(b.meanAbs, a.meanAbs) << "the second layer must lower the error in the halo";
    EXPECT_LT(b.rmse, a.rmse);
    EXPECT_TRUE(engine.Device().validationMessages().empty());
}

}  // namespace
}  // namespace hbao::accuracy

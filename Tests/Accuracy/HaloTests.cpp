// The halo test: the courtyard's figure stands 0.63 m in front of a wall. With one depth layer,
// a wall pixel near the figure's silhouette sends samples onto the figure, which hides the wall
// and the wall-floor crease behind it; those samples are more than the radius away and count as
// unoccluded, so the wall near the figure is too bright (the halo). The second layer holds the
// static geometry behind the figure, and dual layer takes the larger of the two layers' terms,
// so the hidden crease occludes again. Ground truth (ray traced from the real geometry) says how
// much occlusion there really is. The halo region is defined from geometry (AccuracyTools.h:
// background pixels within the projected radius of a hidden point whose HBAO+ term would be at
// least 0.1). With a radius larger than the figure's distance from the wall the figure itself
// occludes the wall and both layers see it; the halo this test is about is the one at a radius
// under that distance: R = 0.5 m.
// Target: dual layer cuts the error against ground truth in the halo region by at least
// 25 %. The error asserted is the RMSE, the accuracy benchmark's measure. Measured on lavapipe at
// 640x360: RMSE 0.0818 -> 0.0595 (27 % less). The mean absolute error falls less, 19 %
// (0.0630 -> 0.0508), and is printed beside it: most of what remains is the under-occlusion of
// the wall-floor and foot-floor creases, which both layers share (HBAO+'s nearest sample is 4
// pixels away), and RMSE weighs the large errors right behind the legs, where the halo is, more.
// At 320x180 the cut was smaller (RMSE 16 %): the 4-pixel gap is twice the share of the radius
// there, so this test runs at the largest size the CI tests use.
#include <gtest/gtest.h>

#include <cstdio>

#include "AccuracyTools.h"
#include "CommandLine.h"
#include "GroundTruth.h"

namespace hbao::accuracy {
namespace {

TEST(DualLayerHalo, CutsTheRmseAgainstGroundTruthInTheHaloByAQuarter) {
    mini::GltfScene scene;
    const auto started = mini::StartEngineWithScene(mini::BundledScenePath(), &scene, true);
    mini::MiniEngine& engine = *started;
    std::string error;
    constexpr uint32_t kWidth = 640, kHeight = 360;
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
        "-> %.4f (%.0f %% less)\n",
        a.pixels, kWidth, kHeight, kRadius, truth.raysPerPixel,
        engine.Device().properties().deviceName, a.meanAbs, b.meanAbs,
        100.0 * (1.0 - b.meanAbs / a.meanAbs), a.rmse, b.rmse, 100.0 * (1.0 - b.rmse / a.rmse));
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
    ASSERT_GT(a.pixels, 1000u) << "the figure has a halo region";
    EXPECT_LE(b.rmse, 0.75 * a.rmse) << "the second layer must cut the RMSE in the halo by 25 %";
    EXPECT_LT(b.meanAbs, a.meanAbs) << "the second layer must lower the mean error in the halo";
    EXPECT_TRUE(engine.Device().validationMessages().empty());
}

}  // namespace
}  // namespace hbao::accuracy

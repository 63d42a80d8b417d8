// The estimator's math: analytic cases, monotonicity and invariants.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "Core/Jitter.h"
#include "Reference/Passes.h"
#include "ReferenceHarness.h"

namespace hbao {
namespace {

using scenes::Convention;
using testing::DefaultCamera;
using testing::RunOptions;
using testing::RunReference;

Parameters NoBlurLinear() {
    Parameters p;
    p.blur.enable = false;
    p.powerExponent = 1.0f;
    p.depthStorage = DepthStorage::FP32;
    return p;
}

// A plane occludes nothing: every sample lies in the plane the normal is perpendicular to.
TEST(ReferenceMath, FlatPlaneIsUnoccludedInEveryConvention) {
    for (Convention convention : {Convention::D3D, Convention::GL, Convention::Vulkan,
                                  Convention::ReversedZ, Convention::ReversedInfinite}) {
        for (float bias : {0.0f, 0.1f}) {
            Parameters p = NoBlurLinear();
            p.bias = bias;
            p.radius = 2.0f;
            p.stepCount = StepCount::Eight;
            p.depthClampMode = DepthClampMode::ClampToBorder;
            RunOptions options;
            options.render.width = 64;
            options.render.height = 48;
            const auto run = RunReference(scenes::FlatFloor(),
                                          DefaultCamera(convention, 64.0 / 48.0), p, options);
            ASSERT_TRUE(run.result.Ok()) << run.result.detail;
            double lowest = 1.0;
            for (double v : run.passes.ao.texels)
                lowest = std::min(lowest, v);
            // Float depth buffers put samples up to ~1e-7 relative off the plane.
            EXPECT_GT(lowest, 1.0 - 1e-4)
                << "convention " << static_cast<int>(convention) << " bias " << bias;
        }
    }
}

// The 90-degree crease seen at 45 degrees by an orthographic camera: for a floor pixel at
// distance t from the crease, a sample whose image offset lands at height h on the wall has
// V = (t, h, dX) against the floor normal (0, 1, 0), so its term is
// saturate(h / |V| - bias) * saturate(1 - |V|^2 / R^2); samples that stay on the floor give 0.
// The expected AO sums that closed form over the documented sample positions; the reference
// gets there through the depth buffer, linearisation, reconstruction and normal estimation.
struct CreaseSetup {
    static constexpr uint32_t kSize = 128;
    static constexpr double kViewHeight = 8.0;  // orthographic extent: 1/16 unit per pixel
    static double Pixel() { return kViewHeight / kSize; }
    static scenes::Camera Camera() {
        return scenes::LookAt(Convention::Orthographic, {-5, 5, 0}, {0, 0, 0}, 0, 1.0, 0.1, 20.0,
                              kViewHeight);
    }
};

double ExpectedCreaseAO(int px, int py, const Parameters& p) {
    const double pixel = CreaseSetup::Pixel();
    const double half = CreaseSetup::kSize / 2.0;
    const double yCentre = (half - py - 0.5) * pixel;  // view Y; the crease is at Y = 0
    const double t = -std::sqrt(2.0) * yCentre;        // floor distance from the crease
    const double radius = p.radius;
    const double radiusPixels = radius / pixel;
    const int steps = static_cast<int>(p.stepCount);
    const double stepSize = radiusPixels / 4.0 / (steps + 1);
    const core::SliceJitter& jitter = core::SliceJitters()[(px % 4) + 4 * (py % 4)];
    double small = 0.0, large = 0.0;
    for (int d = 0; d < 8; ++d) {
        const double angle = 2.0 * std::numbers::pi * d / 8.0;
        const double dirX = std::cos(angle) * jitter.cosAngle - std::sin(angle) * jitter.sinAngle;
        const double dirY = std::sin(angle) * jitter.cosAngle + std::cos(angle) * jitter.sinAngle;
        double ray = 1.0 + jitter.startOffset * stepSize;
        for (int s = 0; s < steps; ++s, ray += stepSize) {
            const int sx = px + 4 * static_cast<int>(std::round(ray * dirX));
            const int sy = py + 4 * static_cast<int>(std::round(ray * dirY));
            const double ySample = (half - sy - 0.5) * pixel;
            double term = 0.0;
            if (ySample > 0.0) {
                const double h = std::sqrt(2.0) * ySample;
                const double dX = (sx - px) * pixel;
                const double length2 = t * t + h * h + dX * dX;
                term = std::clamp(h / std::sqrt(length2) - p.bias, 0.0, 1.0) *
                       std::clamp(1.0 - length2 / (radius * radius), 0.0, 1.0);
            }
            (s == 0 ? small : large) += term;
        }
    }
    const double ao =
        (small * p.smallScaleAO * 2.0 / (1.0 - p.bias) + large * p.largeScaleAO / (1.0 - p.bias)) /
        (8.0 * steps);
    return std::clamp(1.0 - 2.0 * ao, 0.0, 1.0);
}

TEST(ReferenceMath, RightAngleCreaseMatchesTheClosedForm) {
    struct Case {
        float radius, bias, small, large;
        StepCount steps;
    };
    for (const Case& c : {Case{1.0f, 0.0f, 1.0f, 1.0f, StepCount::Four},
                          Case{1.0f, 0.3f, 1.0f, 1.0f, StepCount::Four},
                          Case{0.75f, 0.1f, 2.0f, 0.5f, StepCount::Eight},
                          Case{1.5f, 0.1f, 0.0f, 1.0f, StepCount::Eight}}) {
        Parameters p = NoBlurLinear();
        p.radius = c.radius;
        p.bias = c.bias;
        p.smallScaleAO = c.small;
        p.largeScaleAO = c.large;
        p.stepCount = c.steps;
        RunOptions options;
        options.render.width = options.render.height = CreaseSetup::kSize;
        const auto run = RunReference(scenes::Crease(90.0), CreaseSetup::Camera(), p, options);
        ASSERT_TRUE(run.result.Ok()) << run.result.detail;
        double worst = 0.0, darkest = 1.0;
        const int half = CreaseSetup::kSize / 2;
        // Floor rows below the crease row, away from the image edges (the first floor row's
        // shorter difference reaches onto the wall, so its normal is the wall's: skipped).
        for (int py = half + 1; py < half + 24; ++py) {
            for (int px = 40; px < 88; px += 3) {
                const double expected = ExpectedCreaseAO(px, py, p);
                worst = std::max(worst, std::abs(run.passes.ao.At(px, py) - expected));
                darkest = std::min(darkest, expected);
            }
        }
        EXPECT_LT(worst, 1e-4) << "radius " << c.radius << " bias " << c.bias;
        EXPECT_LT(darkest, 0.9) << "the case must actually be occluded";
    }
}

double MeanFloorAO(float radius, float bias) {
    Parameters p = NoBlurLinear();
    p.radius = radius;
    p.bias = bias;
    RunOptions options;
    options.render.width = options.render.height = CreaseSetup::kSize;
    const auto run = RunReference(scenes::Crease(90.0), CreaseSetup::Camera(), p, options);
    EXPECT_TRUE(run.result.Ok());
    double sum = 0.0;
    int count = 0;
    for (uint32_t y = CreaseSetup::kSize / 2 + 1; y < CreaseSetup::kSize - 8; ++y)
        for (uint32_t x = 8; x < CreaseSetup::kSize - 8; ++x, ++count)
            sum += run.passes.ao.At(x, y);
    return sum / count;
}

TEST(ReferenceMath, CreaseOcclusionGrowsWithRadiusAndFallsWithBias) {
    const double r05 = MeanFloorAO(0.5f, 0.1f), r1 = MeanFloorAO(1.0f, 0.1f),
                 r2 = MeanFloorAO(2.0f, 0.1f);
    EXPECT_GT(r05, r1);  // AO is visibility: lower means more occluded
    EXPECT_GT(r1, r2);
    const double b0 = MeanFloorAO(1.0f, 0.0f), b2 = MeanFloorAO(1.0f, 0.2f),
                 b4 = MeanFloorAO(1.0f, 0.4f);
    EXPECT_LT(b0, b2);
    EXPECT_LT(b2, b4);
}

// An obtuse crease occludes less than a right angle, which occludes less than an acute one.
TEST(ReferenceMath, SharperCreasesOccludeMore) {
    auto mean = [](double angle) {
        Parameters p = NoBlurLinear();
        RunOptions options;
        options.render.width = options.render.height = 64;
        const auto run = RunReference(
            scenes::Crease(angle),
            scenes::LookAt(Convention::D3D, {-4, 3, 0.5}, {0, 0.5, 0}, 60, 1, 0.1, 50), p, options);
        EXPECT_TRUE(run.result.Ok());
        return testing::Mean(run.passes.ao);
    };
    const double acute = mean(60.0), right = mean(90.0), obtuse = mean(135.0);
    EXPECT_LT(acute, right);
    EXPECT_LT(right, obtuse);
}

scenes::Scene Scaled(const scenes::Scene& scene, double k) {
    scenes::Scene out = scene;
    for (auto& primitive : out.primitives) {
        primitive.a *= k;
        if (primitive.kind == scenes::Primitive::Kind::Box) primitive.b *= k;
        primitive.radius *= k;
    }
    return out;
}

// Scaling the scene and MetersToViewSpaceUnits together leaves AO unchanged: radius, falloff and
// the blur sharpness all follow the unit.
TEST(ReferenceMath, SceneScaleWithMetersToViewSpaceUnitsLeavesAOUnchanged) {
    Parameters p;  // defaults: blur on, FP16
    p.depthStorage = DepthStorage::FP32;
    RunOptions options;
    options.render.width = 96;
    options.render.height = 64;
    const glm::dvec3 eye(-2, 3, -6), target(0, 1, 4);
    const auto base =
        RunReference(scenes::Courtyard(),
                     scenes::LookAt(Convention::D3D, eye, target, 60, 1.5, 0.1, 100), p, options);
    ASSERT_TRUE(base.result.Ok());
    for (double k : {0.01, 100.0}) {
        RunOptions scaled = options;
        scaled.metersToViewSpaceUnits = static_cast<float>(k);
        const auto run = RunReference(
            Scaled(scenes::Courtyard(), k),
            scenes::LookAt(Convention::D3D, eye * k, target * k, 60, 1.5, 0.1 * k, 100 * k), p,
            scaled);
        ASSERT_TRUE(run.result.Ok());
        const double worst = testing::MaxAbsDifference(base.passes.finalAO, run.passes.finalAO);
        RecordProperty("max_abs_difference_scale_" + std::to_string(k), std::to_string(worst));
        // Float depth buffers at another scale round differently: allow well under 1/255.
        EXPECT_LT(worst, 1e-3) << "scale " << k;
    }
}

// FP16 depth storage only rounds the depths the coarse pass samples; on an ordinary scene the
// result stays within 2/255 of FP32 storage.
TEST(ReferenceMath, FP16AndFP32StorageAgreeOnOrdinaryScenes) {
    RunOptions options;
    options.render.width = 96;
    options.render.height = 64;
    const auto camera = scenes::LookAt(Convention::D3D, {-2, 3, -6}, {0, 1, 4}, 60, 1.5, 0.1, 100);
    Parameters fp16;
    fp16.depthStorage = DepthStorage::FP16;
    Parameters fp32 = fp16;
    fp32.depthStorage = DepthStorage::FP32;
    const auto a = RunReference(scenes::Courtyard(), camera, fp16, options);
    const auto b = RunReference(scenes::Courtyard(), camera, fp32, options);
    ASSERT_TRUE(a.result.Ok() && b.result.Ok());
    const double worst = testing::MaxAbsDifference(a.passes.finalAO, b.passes.finalAO);
    RecordProperty("fp16_vs_fp32_max_abs_difference", std::to_string(worst));
    EXPECT_LE(worst, 2.0 / 255.0);
    EXPECT_GT(worst, 0.0) << "FP16 must actually round something";
}

TEST(ReferenceMath, RoundToHalfFollowsIEEEBinary16) {
    using reference::RoundToHalf;
    EXPECT_EQ(RoundToHalf(1.0), 1.0);
    EXPECT_EQ(RoundToHalf(65504.0), 65504.0);
    EXPECT_EQ(RoundToHalf(65519.0), 65504.0);
    EXPECT_TRUE(std::isinf(RoundToHalf(65520.0)));
    EXPECT_EQ(RoundToHalf(1.0 + std::ldexp(1.0, -11)), 1.0);  // a tie goes to even
    EXPECT_EQ(RoundToHalf(1.0 + 3 * std::ldexp(1.0, -11)), 1.0 + std::ldexp(1.0, -9));
    EXPECT_EQ(RoundToHalf(std::ldexp(1.0, -25)), 0.0);  // half the smallest step
    EXPECT_EQ(RoundToHalf(3 * std::ldexp(1.0, -25)), std::ldexp(1.0, -23));
    EXPECT_EQ(RoundToHalf(-2.5), -2.5);
    EXPECT_EQ(RoundToHalf(1000.3), 1000.5);  // halves in [512, 1024) are 0.5 apart
}

}  // namespace
}  // namespace hbao

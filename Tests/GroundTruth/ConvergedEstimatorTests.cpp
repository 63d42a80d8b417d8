// The converged HBAO+ estimator: a plane, the crease's per-sample closed form (exact at the
// estimator's sample positions, and its continuum limit as directions and steps grow), equality
// with the CPU reference configured as HBAO+ without jitter, and determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "ConvergedEstimator.h"
#include "Core/Jitter.h"
#include "ProceduralScene.h"
#include "Reference/Passes.h"

namespace hbao::groundtruth {
namespace {

using scenes::Convention;

struct Rendered {
    scenes::RenderedScene scene;
    ConvergedInputs inputs;
};

// Rendered is returned by pointer-stable value: inputs point into scene.
std::unique_ptr<Rendered> Render(const scenes::Scene& scene, const scenes::Camera& camera,
                                 uint32_t width, uint32_t height) {
    auto r = std::make_unique<Rendered>();
    scenes::RenderOptions options;
    options.width = width;
    options.height = height;
    r->scene = scenes::Render(scene, camera, options);
    r->inputs.depth.type = DepthType::HardwareDepths;
    r->inputs.depth.projection = scenes::ToProjection(camera);
    r->inputs.depthTexture = &r->scene.hardwareDepth;
    return r;
}

scenes::Camera DefaultCamera(Convention convention, double aspect) {
    return scenes::LookAt(convention, {0.0, 2.0, -4.0}, {0.0, 0.5, 2.0}, 60.0, aspect, 0.1, 100.0);
}

TEST(ConvergedEstimator, FlatPlaneIsUnoccluded) {
    for (Convention convention : {Convention::D3D, Convention::Vulkan, Convention::ReversedInfinite,
                                  Convention::Orthographic}) {
        const auto r = Render(scenes::FlatFloor(), DefaultCamera(convention, 64.0 / 48.0), 64, 48);
        ConvergedSettings settings;
        settings.radius = 2.0f;
        // Clamp to edge would rebuild off-screen samples at the edge texel's depth, off the plane.
        settings.clampMode = DepthClampMode::ClampToBorder;
        const ConvergedResult result = RunConvergedEstimator(r->inputs, settings);
        ASSERT_TRUE(result.result.Ok()) << result.result.detail;
        double lowest = 1.0;
        for (double v : result.ao.texels)
            lowest = std::min(lowest, v);
        // Float depth buffers put samples up to ~1e-7 relative off the plane.
        EXPECT_GT(lowest, 1.0 - 1e-4) << "convention " << static_cast<int>(convention);
    }
}

// The unit tests' crease (Tests/Unit/ReferenceMathTests.cpp): a floor and a wall at 90 degrees
// seen at 45 degrees by an orthographic camera, 1/16 unit per pixel. A floor pixel at distance t
// from the crease and a sample landing at height h on the wall, dX across: V = (t, h, dX) against
// the floor normal, term = saturate(h / |V| - bias) * saturate(1 - |V|^2 / R^2); samples on the
// floor give 0.
struct Crease {
    static constexpr uint32_t kSize = 128;
    static constexpr double kPixel = 8.0 / kSize;
    static scenes::Camera Camera() {
        return scenes::LookAt(Convention::Orthographic, {-5, 5, 0}, {0, 0, 0}, 0, 1.0, 0.1, 20.0,
                              8.0);
    }
    // The per-sample closed form for a sample offset (ox, oy) pixels from pixel row py.
    static double Term(int py, double ox, double oy, double radius, double bias) {
        const double half = kSize / 2.0;
        const double yCentre = (half - py - 0.5) * kPixel;  // view Y; the crease is at Y = 0
        const double t = -std::sqrt(2.0) * yCentre;
        const double ySample = yCentre - oy * kPixel;
        if (!(ySample > 0.0)) return 0.0;
        const double h = std::sqrt(2.0) * ySample, dX = ox * kPixel;
        const double length2 = t * t + h * h + dX * dX;
        return std::clamp(h / std::sqrt(length2) - bias, 0.0, 1.0) *
               std::clamp(1.0 - length2 / (radius * radius), 0.0, 1.0);
    }
};

// The closed form summed over the converged estimator's own sample positions (full-resolution
// grid, no jitter, D directions, S steps).
double ExpectedAtSamples(int py, double radius, double bias, int directions, int steps) {
    const double radiusPixels = radius / Crease::kPixel;
    const double stepSize = radiusPixels / (steps + 1);
    double small = 0.0, large = 0.0;
    for (int d = 0; d < directions; ++d) {
        const double angle = 2.0 * std::numbers::pi * d / directions;
        double ray = 1.0;
        for (int s = 0; s < steps; ++s, ray += stepSize) {
            const double term = Crease::Term(py, std::round(ray * std::cos(angle)),
                                             std::round(ray * std::sin(angle)), radius, bias);
            (s == 0 ? small : large) += term;
        }
    }
    const double ao = (small * 2.0 / (1.0 - bias) + large / (1.0 - bias)) / (directions * steps);
    return std::clamp(1.0 - 2.0 * ao, 0.0, 1.0);
}

// The estimator's limit for infinitely many directions and steps: the closed form averaged over
// the direction angle and over the sample distance, uniform on [1, 1 + radius in pixels] (the
// ray starts one pixel out); the nearest sample's double weight vanishes in the limit. A
// deterministic midpoint rule, 2048 x 2048 points: the integrand is continuous, so it is
// accurate far beyond what is asserted.
double ContinuumLimit(int py, double radius) {
    constexpr int kAngles = 2048, kDistances = 2048;
    const double radiusPixels = radius / Crease::kPixel;
    double sum = 0.0;
    for (int a = 0; a < kAngles; ++a) {
        const double angle = 2.0 * std::numbers::pi * (a + 0.5) / kAngles;
        const double c = std::cos(angle), s = std::sin(angle);
        for (int k = 0; k < kDistances; ++k) {
            const double rho = 1.0 + radiusPixels * (k + 0.5) / kDistances;
            sum += Crease::Term(py, rho * c, rho * s, radius, 0.0);
        }
    }
    const double mean = sum / (double(kAngles) * kDistances);
    return std::clamp(1.0 - 2.0 * mean, 0.0, 1.0);
}

TEST(ConvergedEstimator, CreaseMatchesTheClosedFormAtItsSamples) {
    const auto r = Render(scenes::Crease(90.0), Crease::Camera(), Crease::kSize, Crease::kSize);
    const int half = Crease::kSize / 2;
    struct Case {
        float radius, bias;
        uint32_t directions, steps;
    };
    for (const Case& c : {Case{1.0f, 0.0f, 8, 4}, Case{1.0f, 0.2f, 16, 8}, Case{2.0f, 0.0f, 64, 32},
                          Case{1.5f, 0.1f, 24, 11}}) {
        ConvergedSettings settings;
        settings.radius = c.radius;
        settings.bias = c.bias;
        settings.directions = c.directions;
        settings.steps = c.steps;
        // Floor rows below the crease row (the first one's normal is the wall's: skipped).
        settings.region = ConvergedSettings::Rect{40, uint32_t(half + 1), 48, 23};
        const ConvergedResult result = RunConvergedEstimator(r->inputs, settings);
        ASSERT_TRUE(result.result.Ok()) << result.result.detail;
        double worst = 0.0, darkest = 1.0;
        for (int py = half + 1; py < half + 24; ++py) {
            const double expected =
                ExpectedAtSamples(py, c.radius, c.bias, int(c.directions), int(c.steps));
            for (int px = 40; px < 88; px += 3) {
                worst = std::max(worst, std::abs(result.ao.At(px, py) - expected));
                darkest = std::min(darkest, expected);
            }
        }
        EXPECT_LT(worst, 1e-4) << c.directions << " x " << c.steps << ", R " << c.radius;
        EXPECT_LT(darkest, 0.9) << "the case must actually be occluded";
    }
}

TEST(ConvergedEstimator, CreaseApproachesTheContinuumLimitAsDirectionsAndStepsGrow) {
    const auto r = Render(scenes::Crease(90.0), Crease::Camera(), Crease::kSize, Crease::kSize);
    const int half = Crease::kSize / 2;
    const double radius = 2.0;
    const int rows[] = {half + 2, half + 5, half + 10, half + 18, half + 28};
    double limits[std::size(rows)];
    for (size_t i = 0; i < std::size(rows); ++i)
        limits[i] = ContinuumLimit(rows[i], radius);
    struct Size {
        uint32_t directions, steps;
    };
    std::vector<double> errors;
    for (const Size& s : {Size{8, 4}, Size{16, 8}, Size{32, 16}, Size{64, 32}, Size{128, 64}}) {
        ConvergedSettings settings;
        settings.radius = static_cast<float>(radius);
        settings.directions = s.directions;
        settings.steps = s.steps;
        settings.region = ConvergedSettings::Rect{60, uint32_t(half + 2), 9, 27};
        const ConvergedResult result = RunConvergedEstimator(r->inputs, settings);
        ASSERT_TRUE(result.result.Ok()) << result.result.detail;
        double worst = 0.0;
        for (size_t i = 0; i < std::size(rows); ++i) {
            for (int px = 60; px < 69; ++px)
                worst = std::max(worst, std::abs(result.ao.At(px, rows[i]) - limits[i]));
        }
        std::printf("  %3u directions x %2u steps: max |converged - continuum limit| %.5f\n",
                    s.directions, s.steps, worst);
        errors.push_back(worst);
    }
    EXPECT_LT(errors[3], 0.5 * errors[0]) << "64 x 32 is much closer than 8 x 4";
    EXPECT_LT(errors[4], errors[0]);
    EXPECT_LT(errors[3], 0.02) << "64 x 32 is converged to a few hundredths";
    EXPECT_LT(errors[4], 0.02);
}

// Configured as HBAO+ (stride 4: the deinterleaved grid, 8 directions, 4 or 8 steps) with a zero
// jitter, the estimator is the reference's CoarseAO run with a zero jitter table, to the bit.
TEST(ConvergedEstimator, EqualsTheReferenceWithoutJitter) {
    std::array<core::SliceJitter, core::kSliceCount> zero;
    zero.fill(core::MakeSliceJitter(1.0, 0.0, 0.0));
    struct Case {
        Convention convention;
        uint32_t steps;
        float bias, small, large;
        DepthClampMode clamp;
        bool inputNormals;
        float radius;
    };
    const uint32_t w = 70, h = 45;  // not multiples of 4
    for (const Case& c :
         {Case{Convention::D3D, 4, 0.2f, 0.0f, 1.0f, DepthClampMode::ClampToEdge, false, 3.0f},
          Case{Convention::Vulkan, 8, 0.1f, 2.0f, 0.5f, DepthClampMode::ClampToBorder, false, 1.5f},
          // 10 units over 45 rows: a larger radius to reach past the 4-pixel nearest sample.
          Case{Convention::Orthographic, 4, 0.0f, 1.0f, 1.0f, DepthClampMode::ClampToEdge, false,
               4.0f},
          Case{Convention::ReversedInfinite, 8, 0.0f, 1.0f, 1.0f, DepthClampMode::ClampToEdge, true,
               1.5f}}) {
        const scenes::Camera camera = DefaultCamera(c.convention, double(w) / h);
        const auto r = Render(scenes::Courtyard(), camera, w, h);
        if (c.inputNormals) {
            r->inputs.normals.enable = true;
            r->inputs.normals.worldToView = scenes::ToMatrix4(camera.view);
            r->inputs.normals.decodeScale = 2.0f;
            r->inputs.normals.decodeBias = -1.0f;
            r->inputs.normalTexture = &r->scene.worldNormals;
        }
        ConvergedSettings settings;
        settings.directions = core::kDirectionCount;
        settings.steps = c.steps;
        settings.sampleStride = 4;
        settings.radius = c.radius;
        settings.bias = c.bias;
        settings.smallScaleAO = c.small;
        settings.largeScaleAO = c.large;
        settings.clampMode = c.clamp;
        const ConvergedResult mine = RunConvergedEstimator(r->inputs, settings);
        ASSERT_TRUE(mine.result.Ok()) << mine.result.detail;

        core::FrameSetup setup = mine.setup;
        ASSERT_EQ(setup.stepCount, c.steps);
        setup.jitters = &zero;
        const reference::Image<double> viewDepth =
            reference::LinearizeDepth(setup, DepthType::HardwareDepths, r->scene.hardwareDepth);
        const reference::Image<glm::dvec3> normals =
            c.inputNormals ? reference::DecodeNormals(setup, r->scene.worldNormals)
                           : reference::ReconstructNormals(setup, viewDepth);
        const reference::Image<double> expected = reference::ReinterleaveAO(
            setup, reference::CoarseAO(setup, reference::DeinterleaveDepth(setup, viewDepth),
                                       nullptr, normals));
        double worst = 0.0, darkest = 1.0;
        for (size_t i = 0; i < expected.texels.size(); ++i) {
            worst = std::max(worst, std::abs(mine.rawAO.texels[i] - expected.texels[i]));
            darkest = std::min(darkest, expected.texels[i]);
        }
        EXPECT_EQ(worst, 0.0) << "convention " << static_cast<int>(c.convention);
        EXPECT_LT(darkest, 0.9) << "the scene must be occluded somewhere, convention "
                                << static_cast<int>(c.convention);
    }
}

TEST(ConvergedEstimator, SameImageForAnyThreadCountAndPowerApplied) {
    const uint32_t w = 48, h = 32;
    const auto r = Render(scenes::Courtyard(), DefaultCamera(Convention::Vulkan, 1.5), w, h);
    ConvergedSettings settings;
    settings.directions = 16;
    settings.steps = 8;
    settings.powerExponent = 2.0f;
    settings.threads = 1;
    const ConvergedResult one = RunConvergedEstimator(r->inputs, settings);
    ASSERT_TRUE(one.result.Ok()) << one.result.detail;
    settings.threads = 3;
    const ConvergedResult three = RunConvergedEstimator(r->inputs, settings);
    EXPECT_EQ(one.ao.texels, three.ao.texels);
    for (size_t i = 0; i < one.ao.texels.size(); ++i)
        EXPECT_EQ(one.ao.texels[i], std::pow(one.rawAO.texels[i], 2.0));
}

TEST(ConvergedEstimator, RefusesWhatItCannotRun) {
    const auto r = Render(scenes::FlatFloor(), DefaultCamera(Convention::D3D, 1.0), 16, 16);
    ConvergedSettings settings;
    settings.directions = 0;
    EXPECT_EQ(RunConvergedEstimator(r->inputs, settings).result.status,
              Status::ParameterOutOfRange);
    settings = ConvergedSettings{};
    settings.powerExponent = 0.5f;  // the library's range is 1 - 4
    EXPECT_EQ(RunConvergedEstimator(r->inputs, settings).result.status,
              Status::ParameterOutOfRange);
    ConvergedInputs none = r->inputs;
    none.depthTexture = nullptr;
    EXPECT_EQ(RunConvergedEstimator(none, ConvergedSettings{}).result.status, Status::NullArgument);
}

}  // namespace
}  // namespace hbao::groundtruth

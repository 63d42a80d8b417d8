// The cross-bilateral blur against values derived by hand from its weight,
// w(r) = exp2(-r^2 / (2 sigma^2) - ((z_r - slope * r - z_0) * sharpness)^2), sigma = (R + 1) / 2.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "Reference/Passes.h"

namespace hbao {
namespace {

using reference::Image;

core::FrameSetup BlurSetup(uint32_t width, double sharpness) {
    core::FrameSetup s;
    s.width = width;
    s.height = 1;
    s.blurRadius = 4;
    s.blurFalloff = 1.0 / (2.0 * 2.5 * 2.5);  // sigma = 2.5
    s.blurSharpness = s.blurForegroundSharpness = sharpness;
    s.powerExponent = 1.0;
    return s;
}

double GaussianWeight(int r) {
    return std::exp2(-r * r * 0.08);
}

// A depth step at x = 8: AO 0 on the near side (z = 1), 1 on the far side (z = 10).
struct Step {
    Image<double> ao{16, 1}, depth{16, 1};
    Step() {
        for (uint32_t x = 0; x < 16; ++x) {
            ao.At(x, 0) = x < 8 ? 0.0 : 1.0;
            depth.At(x, 0) = x < 8 ? 1.0 : 10.0;
        }
    }
};

TEST(Blur, SharpEdgeBleedsOnlyThroughTheSlopeTap) {
    const Step step;
    const auto out = reference::Blur(BlurSetup(16, 16.0), step.ao, step.depth, 0, false);
    // x = 8: the r = 1 tap across the edge sets the slope (-9) and is not depth-tested, so its 0
    // comes in with the Gaussian weight alone; the taps beyond it are rejected by depth.
    double right = 0.0;
    for (int r = 1; r <= 4; ++r)
        right += GaussianWeight(r);
    EXPECT_NEAR(out.At(8, 0), (1.0 + right) / (1.0 + right + GaussianWeight(1)), 1e-12);
    // Two pixels in, nothing crosses the edge.
    EXPECT_NEAR(out.At(10, 0), 1.0, 1e-12);
    EXPECT_NEAR(out.At(5, 0), 0.0, 1e-12);
}

TEST(Blur, ZeroSharpnessIsAPlainGaussian) {
    const Step step;
    const auto out = reference::Blur(BlurSetup(16, 0.0), step.ao, step.depth, 0, false);
    double sum = 1.0, lit = 1.0;  // centre x = 9 is lit
    for (int r = 1; r <= 4; ++r) {
        sum += 2.0 * GaussianWeight(r);
        lit += GaussianWeight(r) + (9 - r >= 8 ? GaussianWeight(r) : 0.0);
    }
    EXPECT_NEAR(out.At(9, 0), lit / sum, 1e-12);
}

// On a sloped surface every tap follows the slope, so the blur is the plain Gaussian even at
// high sharpness.
TEST(Blur, SlopedSurfacesAreNotEdges) {
    Image<double> ao(16, 1), depth(16, 1);
    for (uint32_t x = 0; x < 16; ++x) {
        ao.At(x, 0) = x % 2;
        depth.At(x, 0) = 2.0 + 0.5 * x;
    }
    const auto out = reference::Blur(BlurSetup(16, 16.0), ao, depth, 0, false);
    double sum = 1.0, lit = 0.0;  // centre x = 8 is dark; odd neighbours are lit
    for (int r = 1; r <= 4; ++r) {
        sum += 2.0 * GaussianWeight(r);
        lit += (r % 2) ? 2.0 * GaussianWeight(r) : 0.0;
    }
    EXPECT_NEAR(out.At(8, 0), lit / sum, 1e-12);
}

TEST(Blur, SkyTapsHaveNoWeightAndSkyCentresStayOne) {
    Image<double> ao(9, 1, 1, 0.5), depth(9, 1, 1, 3.0);
    depth.At(6, 0) = std::numeric_limits<double>::infinity();
    ao.At(6, 0) = 1.0;
    ao.At(2, 0) = 0.0;
    const auto out = reference::Blur(BlurSetup(9, 4.0), ao, depth, 0, false);
    EXPECT_EQ(out.At(6, 0), 1.0);
    // x = 4: taps at 2 (AO 0), 3, 5, 7, 8 and the edge-clamped 0/1; 6 is sky and counts for
    // nothing.
    double total = 0.5, weights = 1.0;
    const int taps[] = {3, 2, 1, 0, 5, 6, 7, 8};
    const int distance[] = {1, 2, 3, 4, 1, 2, 3, 4};
    for (int i = 0; i < 8; ++i) {
        if (taps[i] == 6) continue;
        total += GaussianWeight(distance[i]) * ao.At(taps[i], 0);
        weights += GaussianWeight(distance[i]);
    }
    EXPECT_NEAR(out.At(4, 0), total / weights, 1e-12);
}

// The sharpness profile moves from foregroundSharpnessScale * sharpness at the foreground depth to
// sharpness at the background depth.
TEST(Blur, SharpnessProfileScalesWithCentreDepth) {
    auto blurAt = [](double centreDepth, bool profile) {
        Image<double> ao(9, 1, 1, 1.0), depth(9, 1, 1, centreDepth);
        ao.At(2, 0) = 0.0;
        depth.At(2, 0) = centreDepth + 0.1;  // one tap off the plane by 0.1
        core::FrameSetup s = BlurSetup(9, 2.0);
        s.plan.features.blurSharpnessProfile = profile;
        s.blurForegroundSharpness = 8.0;  // scale 4
        s.blurProfileForegroundDepth = 1.0;
        s.blurProfileBackgroundDepth = 3.0;
        return reference::Blur(s, ao, depth, 0, false).At(4, 0);
    };
    auto expected = [](double sharpness) {
        double total = 1.0, weights = 1.0;
        for (int r = 1; r <= 4; ++r) {
            for (int side = 0; side < 2; ++side) {
                const bool dark = side == 0 && r == 2;
                const double delta = dark ? 0.1 * sharpness : 0.0;
                const double w = std::exp2(-r * r * 0.08 - delta * delta);
                total += dark ? 0.0 : w;
                weights += w;
            }
        }
        return total / weights;
    };
    EXPECT_NEAR(blurAt(1.0, true), expected(8.0), 1e-12);  // foreground: 4 x 2
    EXPECT_NEAR(blurAt(2.0, true), expected(5.0), 1e-12);  // half way
    EXPECT_NEAR(blurAt(3.0, true), expected(2.0), 1e-12);  // background
    EXPECT_NEAR(blurAt(1.0, false), expected(2.0), 1e-12);
}

TEST(Blur, YAxisAndPowerExponent) {
    Image<double> ao(1, 9, 1, 0.5), depth(1, 9, 1, 2.0);
    core::FrameSetup s = BlurSetup(1, 16.0);
    s.height = 9;
    s.powerExponent = 2.0;
    const auto out = reference::Blur(s, ao, depth, 1, true);
    EXPECT_NEAR(out.At(0, 4), 0.25, 1e-12);
}

}  // namespace
}  // namespace hbao

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "Core/Jitter.h"

namespace hbao {
namespace {

// std::mt19937's first output for its default seed is fixed by the C++ standard; the table must be
// built from it, so every platform and backend gets the same jitter.
TEST(Jitter, FirstSliceComesFromTheStandardsFirstMersenneTwisterOutput) {
    const double r1 = 3499211612.0 / 4294967296.0;
    const double angle = 2.0 * std::numbers::pi * r1 / 8.0;
    const core::SliceJitter& first = core::SliceJitters()[0];
    EXPECT_DOUBLE_EQ(first.cosAngle, std::cos(angle));
    EXPECT_DOUBLE_EQ(first.sinAngle, std::sin(angle));
}

TEST(Jitter, ValuesAreInRangeDistinctAndStable) {
    const auto& jitters = core::SliceJitters();
    for (size_t i = 0; i < jitters.size(); ++i) {
        const core::SliceJitter& j = jitters[i];
        const double angle = std::atan2(j.sinAngle, j.cosAngle);
        EXPECT_GE(angle, 0.0);
        EXPECT_LT(angle, 2.0 * std::numbers::pi / 8.0);
        EXPECT_NEAR(j.cosAngle * j.cosAngle + j.sinAngle * j.sinAngle, 1.0, 1e-12);
        EXPECT_GE(j.startOffset, 0.0);
        EXPECT_LT(j.startOffset, 1.0);
        for (size_t k = 0; k < i; ++k)
            EXPECT_NE(jitters[k].startOffset, j.startOffset);
    }
    EXPECT_EQ(&core::SliceJitters(), &jitters);
}

// Direction d of a slice is the unit vector at 2 pi d / 8 plus the slice's angle.
TEST(Jitter, DirectionsAreTheEightAnglesRotatedByTheSlicesAngle) {
    for (const core::SliceJitter& j : core::SliceJitters()) {
        const double rotation = std::atan2(j.sinAngle, j.cosAngle);
        for (int d = 0; d < core::kDirectionCount; ++d) {
            const double angle = rotation + 2.0 * std::numbers::pi * d / 8.0;
            EXPECT_NEAR(j.directions[d][0], std::cos(angle), 1e-15) << d;
            EXPECT_NEAR(j.directions[d][1], std::sin(angle), 1e-15) << d;
        }
    }
}

}  // namespace
}  // namespace hbao

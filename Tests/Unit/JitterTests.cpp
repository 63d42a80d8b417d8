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

}  // namespace
}  // namespace hbao

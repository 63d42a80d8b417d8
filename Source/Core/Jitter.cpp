#include "Core/Jitter.h"

#include <cmath>
#include <numbers>
#include <random>

namespace hbao::core {

SliceJitter MakeSliceJitter(double cosAngle, double sinAngle, double startOffset) {
    SliceJitter jitter{cosAngle, sinAngle, startOffset, {}};
    for (int d = 0; d < kDirectionCount; ++d) {
        const double angle = 2.0 * std::numbers::pi * d / kDirectionCount;
        const double c = std::cos(angle), s = std::sin(angle);
        jitter.directions[d] = {c * cosAngle - s * sinAngle, s * cosAngle + c * sinAngle};
    }
    return jitter;
}

namespace {

std::array<SliceJitter, kSliceCount> MakeJitters() {
    std::mt19937 generator;  // default seed 5489: the table is the same on every platform
    std::array<SliceJitter, kSliceCount> jitters{};
    for (SliceJitter& jitter : jitters) {
        const double r1 = static_cast<double>(generator()) / 4294967296.0;
        const double r2 = static_cast<double>(generator()) / 4294967296.0;
        const double angle = 2.0 * std::numbers::pi * r1 / kDirectionCount;
        jitter = MakeSliceJitter(std::cos(angle), std::sin(angle), r2);
    }
    return jitters;
}

}  // namespace

const std::array<SliceJitter, kSliceCount>& SliceJitters() {
    static const std::array<SliceJitter, kSliceCount> jitters = MakeJitters();
    return jitters;
}

}  // namespace hbao::core

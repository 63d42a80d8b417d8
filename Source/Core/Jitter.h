// The 16 per-slice jitter values. Each quarter-resolution slice is processed with ONE rotation
// and start offset instead of a per-pixel random texture: neighbouring full-resolution pixels
// still get 16 different sample patterns, and every thread of a slice reads the same pattern,
// which keeps the slice's texture fetches coherent.
#pragma once

#include <array>

namespace hbao::core {

inline constexpr int kSliceCount = 16;     // 4 x 4 deinterleaved slices
inline constexpr int kDirectionCount = 8;  // sampling directions per pixel

struct SliceJitter {
    double cosAngle;  // rotation of the 8 directions: angle = 2 pi r1 / 8
    double sinAngle;
    double startOffset;  // r2 in [0,1): the ray starts at 1 + r2 * stepSize
    // Direction d (x, y): the angle 2 pi d / 8 rotated by the slice's angle. Made once here, so
    // that neither the GPU (per pixel) nor the reference rebuilds it from cos and sin.
    std::array<std::array<double, 2>, kDirectionCount> directions;
};

// A slice's jitter from its rotation (cos, sin) and start offset, with its directions.
SliceJitter MakeSliceJitter(double cosAngle, double sinAngle, double startOffset);

// Slice k = i + 4j holds the full-resolution pixels (4x + i, 4y + j). Drawn from std::mt19937
// with its default seed: r1 then r2 per slice, slices in order, each output divided by 2^32.
const std::array<SliceJitter, kSliceCount>& SliceJitters();

}  // namespace hbao::core

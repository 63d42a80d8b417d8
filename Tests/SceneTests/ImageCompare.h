// Golden-image comparison in the spirit of Filament's renderdiff: a case passes when every pixel
// but an allowed fraction is within a maximum absolute difference, per channel, in 8-bit units.
#pragma once

#include <cstdint>
#include <string>

#include "Image.h"  // the mini-engine's, the type its frames and PNGs come in

namespace hbao::scenetests {

using mini::Float4;
using mini::Image;

struct Tolerance {
    int maxAbsDifference = 5;        // in 1/255
    double allowedFraction = 0.001;  // of the pixels, which may differ by more
};

struct Comparison {
    bool sizeMatches = false;
    int maxDifference = 0;    // in 1/255, over every channel compared
    uint64_t pixelsOver = 0;  // pixels with a channel beyond the tolerance
    uint64_t pixels = 0;
    double meanDifference = 0.0;  // in 1/255
    bool Passes(const Tolerance& t) const {
        return sizeMatches &&
               static_cast<double>(pixelsOver) <= t.allowedFraction * static_cast<double>(pixels);
    }
    std::string Describe(const Tolerance& t) const;
};

// Compares the R, G and B channels (AO images are grey: R = G = B).
Comparison Compare(const Image<Float4>& actual, const Image<Float4>& golden, const Tolerance& t);

// A heat map of |actual - golden| (largest channel): black where equal, blue within the
// tolerance, red to yellow beyond it.
Image<Float4> DifferenceHeatMap(const Image<Float4>& actual, const Image<Float4>& golden,
                                const Tolerance& t);

// The two images next to each other, a gap of white between (the README's pairs).
Image<Float4> SideBySide(const Image<Float4>& left, const Image<Float4>& right, uint32_t gap);

}  // namespace hbao::scenetests

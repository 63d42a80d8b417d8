#include "ImageCompare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hbao::scenetests {

namespace {

int Byte(float v) {
    return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

int PixelDifference(const Float4& a, const Float4& b) {
    return std::max({std::abs(Byte(a.r) - Byte(b.r)), std::abs(Byte(a.g) - Byte(b.g)),
                     std::abs(Byte(a.b) - Byte(b.b))});
}

}  // namespace

std::string Comparison::Describe(const Tolerance& t) const {
    if (!sizeMatches) return "the image sizes differ";
    char text[256];
    std::snprintf(text, sizeof(text),
                  "%llu of %llu pixels (%.3f %%) differ by more than %d/255 (allowed %.3f %%); "
                  "max %d/255, mean %.3f/255",
                  static_cast<unsigned long long>(pixelsOver),
                  static_cast<unsigned long long>(pixels),
                  100.0 * static_cast<double>(pixelsOver) / std::max<double>(1.0, double(pixels)),
                  t.maxAbsDifference, 100.0 * t.allowedFraction, maxDifference, meanDifference);
    return text;
}

Comparison Compare(const Image<Float4>& actual, const Image<Float4>& golden, const Tolerance& t) {
    Comparison c;
    c.sizeMatches = actual.width == golden.width && actual.height == golden.height;
    if (!c.sizeMatches) return c;
    c.pixels = actual.texels.size();
    double sum = 0.0;
    for (size_t i = 0; i < actual.texels.size(); ++i) {
        const int d = PixelDifference(actual.texels[i], golden.texels[i]);
        c.maxDifference = std::max(c.maxDifference, d);
        if (d > t.maxAbsDifference) ++c.pixelsOver;
        sum += d;
    }
    c.meanDifference = sum / std::max<double>(1.0, double(c.pixels));
    return c;
}

Image<Float4> DifferenceHeatMap(const Image<Float4>& actual, const Image<Float4>& golden,
                                const Tolerance& t) {
    const uint32_t w = std::min(actual.width, golden.width);
    const uint32_t h = std::min(actual.height, golden.height);
    Image<Float4> map(w, h, 1, Float4{0, 0, 0, 1});
    for (uint32_t y = 0; y < h; ++y) {
        for (uint32_t x = 0; x < w; ++x) {
            const int d = PixelDifference(actual.At(x, y), golden.At(x, y));
            Float4& out = map.At(x, y);
            if (d == 0) continue;
            if (d <= t.maxAbsDifference) {
                out = {0.0f, 0.0f, 0.3f + 0.7f * float(d) / float(t.maxAbsDifference), 1.0f};
            } else {
                const float s = std::min(1.0f, float(d - t.maxAbsDifference) / 64.0f);
                out = {1.0f, s, 0.0f, 1.0f};
            }
        }
    }
    return map;
}

Image<Float4> SideBySide(const Image<Float4>& left, const Image<Float4>& right, uint32_t gap) {
    const uint32_t h = std::max(left.height, right.height);
    Image<Float4> out(left.width + gap + right.width, h, 1, Float4{1, 1, 1, 1});
    for (uint32_t y = 0; y < left.height; ++y)
        for (uint32_t x = 0; x < left.width; ++x)
            out.At(x, y) = left.At(x, y);
    for (uint32_t y = 0; y < right.height; ++y)
        for (uint32_t x = 0; x < right.width; ++x)
            out.At(left.width + gap + x, y) = right.At(x, y);
    return out;
}

}  // namespace hbao::scenetests

// The mini-engine's CPU images (frames read back, PNGs): row-major, row 0 at the top, samples of
// a texel adjacent. Its own type, since an engine has no access to the library's reference.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hbao::mini {

template <typename T>
struct Image {
    uint32_t width = 0;
    uint32_t height = 0;
    uint32_t sampleCount = 1;
    std::vector<T> texels;

    Image() = default;
    Image(uint32_t w, uint32_t h, uint32_t samples = 1, T fill = T{})
        : width(w),
          height(h),
          sampleCount(samples),
          texels(static_cast<size_t>(w) * h * samples, fill) {}

    T& At(uint32_t x, uint32_t y, uint32_t sample = 0) {
        return texels[(static_cast<size_t>(y) * width + x) * sampleCount + sample];
    }
    const T& At(uint32_t x, uint32_t y, uint32_t sample = 0) const {
        return texels[(static_cast<size_t>(y) * width + x) * sampleCount + sample];
    }
};

struct Float4 {
    float r = 0, g = 0, b = 0, a = 0;
};

}  // namespace hbao::mini

// Plain CPU images for the reference: row-major, row 0 at the top, samples of a texel adjacent.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hbao::reference {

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

// The 16 quarter-resolution slices: slice k = i + 4j holds full-resolution pixel (4x+i, 4y+j).
template <typename T>
struct SliceImages {
    uint32_t width = 0;   // ceil(full width / 4)
    uint32_t height = 0;  // ceil(full height / 4)
    std::vector<T> texels;

    SliceImages() = default;
    SliceImages(uint32_t w, uint32_t h, T fill = T{})
        : width(w), height(h), texels(static_cast<size_t>(w) * h * 16, fill) {}

    T& At(uint32_t slice, uint32_t x, uint32_t y) {
        return texels[(static_cast<size_t>(slice) * height + y) * width + x];
    }
    const T& At(uint32_t slice, uint32_t x, uint32_t y) const {
        return texels[(static_cast<size_t>(slice) * height + y) * width + x];
    }
};

struct Float4 {
    float r = 0, g = 0, b = 0, a = 0;
};

}  // namespace hbao::reference

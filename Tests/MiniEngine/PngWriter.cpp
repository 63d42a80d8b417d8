#include "PngWriter.h"

#include <stb_image_write.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <vector>

namespace hbao::mini {
namespace {

uint8_t ToByte(double v) {
    return static_cast<uint8_t>(std::clamp(v, 0.0, 1.0) * 255.0 + 0.5);
}

bool Write(const std::string& path, uint32_t w, uint32_t h, int channels,
           const std::vector<uint8_t>& bytes) {
    if (stbi_write_png(path.c_str(), static_cast<int>(w), static_cast<int>(h), channels,
                       bytes.data(), static_cast<int>(w) * channels) == 0) {
        std::fprintf(stderr, "error: cannot write %s\n", path.c_str());
        return false;
    }
    return true;
}

}  // namespace

bool WriteGrey(const std::string& path, const Image<double>& image) {
    std::vector<uint8_t> bytes(static_cast<size_t>(image.width) * image.height);
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x)
            bytes[static_cast<size_t>(y) * image.width + x] = ToByte(image.At(x, y));
    return Write(path, image.width, image.height, 1, bytes);
}

bool WriteRgb(const std::string& path, const Image<Float4>& image) {
    std::vector<uint8_t> bytes(static_cast<size_t>(image.width) * image.height * 3);
    for (uint32_t y = 0; y < image.height; ++y) {
        for (uint32_t x = 0; x < image.width; ++x) {
            const Float4& t = image.At(x, y);
            uint8_t* out = &bytes[(static_cast<size_t>(y) * image.width + x) * 3];
            out[0] = ToByte(t.r);
            out[1] = ToByte(t.g);
            out[2] = ToByte(t.b);
        }
    }
    return Write(path, image.width, image.height, 3, bytes);
}

}  // namespace hbao::mini

#include "PngReader.h"

#include <stb_image.h>

namespace hbao::mini {

bool ReadPng(const std::string& path, Image<Float4>* image, std::string* error) {
    int w = 0, h = 0, channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
    if (data == nullptr) {
        *error = path + ": " + (stbi_failure_reason() ? stbi_failure_reason() : "unreadable");
        return false;
    }
    *image = Image<Float4>(static_cast<uint32_t>(w), static_cast<uint32_t>(h));
    for (size_t i = 0; i < image->texels.size(); ++i)
        image->texels[i] = {data[4 * i] / 255.0f, data[4 * i + 1] / 255.0f,
                            data[4 * i + 2] / 255.0f, data[4 * i + 3] / 255.0f};
    stbi_image_free(data);
    return true;
}

}  // namespace hbao::mini

// Writing images as 8-bit PNG (stb_image_write).
#pragma once

#include <string>

#include "Image.h"

namespace hbao::mini {

// Values are clamped to [0,1]. Returns false (and says why on stderr) when the file cannot be
// written.
bool WriteGrey(const std::string& path, const Image<double>& image);
bool WriteRgb(const std::string& path, const Image<Float4>& image);

}  // namespace hbao::mini

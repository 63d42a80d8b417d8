// Reading 8-bit PNG files back (stb_image): goldens and screenshots in the tests.
#pragma once

#include <string>

#include "Image.h"

namespace hbao::mini {

// RGBA in [0,1] (grey files give r = g = b). False, with the reason in *error, when the file is
// missing or not a PNG.
bool ReadPng(const std::string& path, Image<Float4>* image, std::string* error);

}  // namespace hbao::mini

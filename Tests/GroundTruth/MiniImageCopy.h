// The reference's images (the ground truth's, the converged estimator's) as the mini-engine's,
// to compare them with its frames or write them with its PNG writer: the same layout, copied.
#pragma once

#include "Image.h"
#include "Reference/Image.h"

namespace hbao::groundtruth {

template <typename T>
mini::Image<T> ToMiniImage(const reference::Image<T>& image) {
    mini::Image<T> out(image.width, image.height, image.sampleCount);
    out.texels = image.texels;
    return out;
}

}  // namespace hbao::groundtruth

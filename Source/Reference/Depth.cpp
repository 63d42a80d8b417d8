// LinearizeDepth and DeinterleaveDepth, plus the position and FP16 helpers every pass shares.
#include <algorithm>
#include <cmath>
#include <limits>

#include "Reference/Passes.h"

namespace hbao::reference {
namespace {
constexpr double kSky = std::numeric_limits<double>::infinity();
}

bool IsSky(double viewDepth) {
    return !(viewDepth < kSky);
}

glm::dvec3 ViewPosition(const core::FrameSetup& setup, int x, int y, double z) {
    const core::ProjectionInfo& p = setup.projection;
    const double u = (x + 0.5) / setup.width;
    const double v = (y + 0.5) / setup.height;
    const double k = p.orthographic ? 1.0 : z;
    return glm::dvec3((u * p.uvToViewScale[0] + p.uvToViewOffset[0]) * k,
                      (v * p.uvToViewScale[1] + p.uvToViewOffset[1]) * k, z);
}

double RoundToHalf(double value) {
    if (!std::isfinite(value) || value == 0.0) return value;
    const double magnitude = std::abs(value);
    // 65504 is the largest half; from halfway to the next power of two up it rounds to infinity.
    if (magnitude >= 65520.0) return std::copysign(kSky, value);
    int exponent = 0;
    std::frexp(magnitude, &exponent);  // magnitude in [2^(e-1), 2^e)
    // 10 fraction bits for normal halves; subnormals share the spacing of 2^-24.
    const double spacing = std::ldexp(1.0, std::max(exponent - 11, -24));
    return std::copysign(std::nearbyint(magnitude / spacing) * spacing, value);
}

Image<double> LinearizeDepth(const core::FrameSetup& setup, DepthType type,
                             const Image<float>& depthTexture) {
    const core::ProjectionInfo& p = setup.projection;
    Image<double> out(setup.width, setup.height, 1, kSky);
    const double rangeScale = 1.0 / (setup.depthRangeMax - setup.depthRangeMin);
    for (uint32_t y = 0; y < setup.height; ++y) {
        for (uint32_t x = 0; x < setup.width; ++x) {
            const double d = depthTexture.At(setup.viewportX + x, setup.viewportY + y, 0);
            double z = kSky;
            if (type == DepthType::ViewDepths) {
                const bool behind = !p.orthographic && !(d > 0.0);
                if (std::isfinite(d) && !behind && d < p.farPlane) z = d;
            } else if (std::isfinite(d)) {
                // Sky is decided on the stored depth, exactly: a cleared buffer holds exactly the
                // far value, whatever rounding the matrix arithmetic has.
                const double normalized = (d - setup.depthRangeMin) * rangeScale;
                const bool beyondFar = p.reversedZ ? normalized <= 0.0 : normalized >= 1.0;
                const double linear = p.depthScale * normalized + p.depthOffset;
                if (!beyondFar) {
                    if (p.orthographic) {
                        z = linear;
                    } else if (linear > 0.0) {
                        z = 1.0 / linear;
                    }
                }
                if (!std::isfinite(z) || (!p.orthographic && !(z > 0.0))) z = kSky;
            }
            out.At(x, y) = z;
        }
    }
    return out;
}

SliceImages<double> DeinterleaveDepth(const core::FrameSetup& setup,
                                      const Image<double>& viewDepth) {
    const bool fp16 = setup.plan.features.fp16Depth;
    SliceImages<double> out(setup.quarterWidth, setup.quarterHeight, kSky);
    for (uint32_t slice = 0; slice < 16; ++slice) {
        const uint32_t i = slice % 4, j = slice / 4;
        for (uint32_t qy = 0; qy < out.height; ++qy) {
            for (uint32_t qx = 0; qx < out.width; ++qx) {
                // Texels past the image edge (sizes not a multiple of 4) hold the nearest image
                // pixel, so clamp-to-edge samples that land there read the edge depth.
                const uint32_t fx = std::min(4 * qx + i, setup.width - 1);
                const uint32_t fy = std::min(4 * qy + j, setup.height - 1);
                const double z = viewDepth.At(fx, fy);
                out.At(slice, qx, qy) = fp16 ? RoundToHalf(z) : z;
            }
        }
    }
    return out;
}

}  // namespace hbao::reference

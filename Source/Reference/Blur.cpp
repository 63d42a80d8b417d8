// BlurX / BlurY: the cross-bilateral blur, and the power exponent.
#include <algorithm>
#include <cmath>

#include "Reference/Passes.h"

namespace hbao::reference {

Image<double> Blur(const core::FrameSetup& setup, const Image<double>& ao,
                   const Image<double>& viewDepth, int axis, bool applyPower) {
    const int width = static_cast<int>(setup.width), height = static_cast<int>(setup.height);
    const int radius = static_cast<int>(setup.blurRadius);
    const bool profile = setup.plan.features.blurSharpnessProfile;
    Image<double> out(setup.width, setup.height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const double z0 = viewDepth.At(x, y);
            if (IsSky(z0)) {
                out.At(x, y) = 1.0;
                continue;
            }
            double sharpness = setup.blurSharpness;
            if (profile) {
                const double t = std::clamp(
                    (z0 - setup.blurProfileForegroundDepth) /
                        (setup.blurProfileBackgroundDepth - setup.blurProfileForegroundDepth),
                    0.0, 1.0);
                sharpness = setup.blurForegroundSharpness +
                            (setup.blurSharpness - setup.blurForegroundSharpness) * t;
            }
            // Taps beyond the image reuse the edge pixel.
            const auto tap = [&](int r, double* z, double* value) {
                const int tx = axis == 0 ? std::clamp(x + r, 0, width - 1) : x;
                const int ty = axis == 1 ? std::clamp(y + r, 0, height - 1) : y;
                *z = viewDepth.At(tx, ty);
                *value = ao.At(tx, ty);
            };
            double total = ao.At(x, y), weightSum = 1.0;
            for (int side = -1; side <= 1; side += 2) {
                // The r = 1 tap gives the depth slope on this side, so a sloped surface is not
                // mistaken for an edge; that tap is therefore never depth-tested itself.
                double z1, unused;
                tap(side, &z1, &unused);
                const double slope = IsSky(z1) ? 0.0 : z1 - z0;
                for (int r = 1; r <= radius; ++r) {
                    double z, value;
                    tap(side * r, &z, &value);
                    if (IsSky(z)) continue;
                    const double delta = (z - slope * r - z0) * sharpness;
                    const double w = std::exp2(-r * r * setup.blurFalloff - delta * delta);
                    total += w * value;
                    weightSum += w;
                }
            }
            const double blurred = total / weightSum;
            out.At(x, y) = applyPower ? std::pow(blurred, setup.powerExponent) : blurred;
        }
    }
    return out;
}

Image<double> ApplyPower(const core::FrameSetup& setup, const Image<double>& ao) {
    Image<double> out = ao;
    for (double& v : out.texels)
        v = std::pow(v, setup.powerExponent);
    return out;
}

}  // namespace hbao::reference

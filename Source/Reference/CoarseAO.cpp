// CoarseAO: the horizon-based estimator on each quarter-resolution slice, and ReinterleaveAO.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "Reference/Passes.h"

namespace hbao::reference {
namespace {

double Saturate(double v) {
    return std::clamp(v, 0.0, 1.0);
}

// A sample's slice texel is its centre's plus the offset, rounded to the nearest whole texel
// with ties to even (what the GPU's rounding by addition gives for free), so every sample reads
// one texel of the slice and no filtering mixes depths across an edge. Offsets stay under
// 2^20 + 1 texels because the radius is bounded (kMaxRadiusPixels), so int cannot overflow.
int SampleTexel(int centre, double offset) {
    return static_cast<int>(std::nearbyint(centre + offset));
}

double SampleTerm(const glm::dvec3& centre, const glm::dvec3& normal, const glm::dvec3& sample,
                  double bias, double invRadius2) {
    const glm::dvec3 v = sample - centre;
    const double length2 = glm::dot(v, v);
    if (!(length2 > 0.0)) return 0.0;
    const double cosine = glm::dot(normal, v) / std::sqrt(length2);
    return Saturate(cosine - bias) * Saturate(1.0 - length2 * invRadius2);
}

}  // namespace

SliceImages<double> CoarseAO(const core::FrameSetup& setup, const SliceImages<double>& sliceDepth,
                             const SliceImages<double>* secondLayer,
                             const Image<glm::dvec3>& normals) {
    const core::FeatureSwitches& f = setup.plan.features;
    const int steps = static_cast<int>(setup.stepCount);
    const int qw = static_cast<int>(sliceDepth.width), qh = static_cast<int>(sliceDepth.height);
    const int width = static_cast<int>(setup.width), height = static_cast<int>(setup.height);
    SliceImages<double> out(sliceDepth.width, sliceDepth.height, 1.0);

    for (int slice = 0; slice < 16; ++slice) {
        const int i = slice % 4, j = slice / 4;
        const core::SliceJitter& jitter = (*setup.jitters)[slice];
        for (int qy = 0; qy < qh; ++qy) {
            for (int qx = 0; qx < qw; ++qx) {
                const int fx = 4 * qx + i, fy = 4 * qy + j;
                if (fx >= width || fy >= height) continue;  // never reinterleaved
                const double z = sliceDepth.At(slice, qx, qy);
                if (IsSky(z)) continue;  // a sky centre is exactly 1

                const glm::dvec3 centre = ViewPosition(setup, fx, fy, z);
                const glm::dvec3& normal = normals.At(fx, fy);
                double radiusPixels = core::RadiusPixelsAt(setup, z);
                double invRadius2 = 1.0 / (setup.radius * setup.radius);
                if (f.backgroundAO) {
                    const double s = std::max(1.0, setup.backgroundRadiusPixels / radiusPixels);
                    radiusPixels *= s;
                    invRadius2 /= s * s;
                }
                if (f.foregroundAO) {
                    const double s = std::min(1.0, setup.foregroundRadiusPixels / radiusPixels);
                    radiusPixels *= s;
                    invRadius2 /= s * s;
                }
                // Under one pixel nothing can be resolved: unoccluded, no samples taken.
                if (radiusPixels < 1.0) continue;
                radiusPixels = std::min(radiusPixels, core::kMaxRadiusPixels);

                const double stepSize = (radiusPixels / 4.0) / (steps + 1);  // quarter-res texels
                double smallScale = 0.0, largeScale = 0.0;
                for (int d = 0; d < core::kDirectionCount; ++d) {
                    const double dirX = jitter.directions[d][0], dirY = jitter.directions[d][1];
                    double ray = 1.0 + jitter.startOffset * stepSize;
                    for (int step = 0; step < steps; ++step, ray += stepSize) {
                        const int sqx = SampleTexel(qx, ray * dirX);
                        const int sqy = SampleTexel(qy, ray * dirY);
                        const int sx = 4 * sqx + i, sy = 4 * sqy + j;
                        const bool offImage = sx < 0 || sy < 0 || sx >= width || sy >= height;
                        double term = 0.0;
                        if (!(offImage && f.clampToBorder)) {
                            const int cx = std::clamp(sqx, 0, qw - 1);
                            const int cy = std::clamp(sqy, 0, qh - 1);
                            const double sz = sliceDepth.At(slice, cx, cy);
                            if (!IsSky(sz)) {
                                term = SampleTerm(centre, normal, ViewPosition(setup, sx, sy, sz),
                                                  setup.bias, invRadius2);
                            }
                            if (secondLayer != nullptr) {
                                const double sz2 = secondLayer->At(slice, cx, cy);
                                if (!IsSky(sz2)) {
                                    term =
                                        std::max(term, SampleTerm(centre, normal,
                                                                  ViewPosition(setup, sx, sy, sz2),
                                                                  setup.bias, invRadius2));
                                }
                            }
                        }
                        (step == 0 ? smallScale : largeScale) += term;
                    }
                }
                double ao =
                    (smallScale * setup.smallScaleWeight + largeScale * setup.largeScaleWeight) /
                    (core::kDirectionCount * steps);
                if (f.depthThreshold) {
                    ao *= Saturate((1.0 - z / setup.depthThresholdMax) *
                                   setup.depthThresholdSharpness);
                }
                out.At(slice, qx, qy) = Saturate(1.0 - 2.0 * ao);
            }
        }
    }
    return out;
}

bool OutOfReach(const core::FrameSetup& setup, int x, int y, double z) {
    const core::FeatureSwitches& f = setup.plan.features;
    const core::ProjectionInfo& p = setup.projection;
    const double radiusPixels = core::RadiusPixelsAt(setup, z);
    double scale = 1.0;
    if (f.backgroundAO) scale = std::max(1.0, setup.backgroundRadiusPixels / radiusPixels);
    if (f.foregroundAO)
        scale *= std::min(1.0, setup.foregroundRadiusPixels / (radiusPixels * scale));
    if (radiusPixels * scale < 1.0) return true;
    const double m = 4.0 * std::min(std::abs(p.uvToViewScale[0]) / setup.width,
                                    std::abs(p.uvToViewScale[1]) / setup.height);
    double reach2 = m * m;
    if (!p.orthographic) {
        const glm::dvec3 a = ViewPosition(setup, x, y, 1.0);
        const double spread = std::hypot(a.x, a.y) + m;
        reach2 *= z * z / (1.0 + spread * spread);
    }
    return setup.radius * setup.radius * scale * scale <= HBAO_OUT_OF_REACH_MARGIN * reach2;
}

CoverageCounts CountCoverage(const core::FrameSetup& setup, const SliceImages<double>& sliceDepth) {
    CoverageCounts counts;
    for (uint32_t y = 0; y < setup.height; y += 16) {
        for (uint32_t x = 0; x < setup.width; ++x) {
            ++counts.pixels;
            const double z = sliceDepth.At((x % 4) + 4 * (y % 4), x / 4, y / 4);
            if (IsSky(z)) continue;
            ++counts.covered;
            counts.outOfReach += OutOfReach(setup, static_cast<int>(x), static_cast<int>(y), z);
        }
    }
    return counts;
}

Image<double> ReinterleaveAO(const core::FrameSetup& setup, const SliceImages<double>& sliceAO) {
    Image<double> out(setup.width, setup.height);
    for (uint32_t y = 0; y < setup.height; ++y)
        for (uint32_t x = 0; x < setup.width; ++x)
            out.At(x, y) = sliceAO.At((x % 4) + 4 * (y % 4), x / 4, y / 4);
    return out;
}

}  // namespace hbao::reference

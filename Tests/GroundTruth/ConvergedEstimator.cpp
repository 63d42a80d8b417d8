// The converged HBAO+ estimator (ConvergedEstimator.h), rows over threads, in double precision.
#include "ConvergedEstimator.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>
#include <thread>
#include <vector>

#include <glm/geometric.hpp>

#include "Core/ResultBuilder.h"
#include "Reference/Passes.h"

namespace hbao::groundtruth {
namespace {

double Saturate(double v) {
    return std::clamp(v, 0.0, 1.0);
}

// The reference's per-sample term (CoarseAO.cpp keeps its own private), operation for operation,
// so the two agree to the last bit.
double SampleTerm(const glm::dvec3& centre, const glm::dvec3& normal, const glm::dvec3& sample,
                  double bias, double invRadius2) {
    const glm::dvec3 v = sample - centre;
    const double length2 = glm::dot(v, v);
    if (!(length2 > 0.0)) return 0.0;
    const double cosine = glm::dot(normal, v) / std::sqrt(length2);
    return Saturate(cosine - bias) * Saturate(1.0 - length2 * invRadius2);
}

Parameters AsParameters(const ConvergedSettings& s) {
    Parameters p;
    p.radius = s.radius;
    p.bias = s.bias;
    p.smallScaleAO = s.smallScaleAO;
    p.largeScaleAO = s.largeScaleAO;
    p.powerExponent = s.powerExponent;
    p.depthStorage = DepthStorage::FP32;
    p.depthClampMode = s.clampMode;
    p.blur.enable = false;
    // Only the reference's CoarseAO reads it (the tests' HBAO+-without-jitter configuration).
    p.stepCount = s.steps == 8 ? StepCount::Eight : StepCount::Four;
    return p;
}

template <typename Row>
void ForRows(uint32_t first, uint32_t end, unsigned threads, Row row) {
    if (end <= first) return;
    unsigned count = threads != 0 ? threads : std::thread::hardware_concurrency();
    count = std::clamp(count, 1u, end - first);
    std::atomic<uint32_t> next{first};
    const auto work = [&] {
        for (uint32_t y = next.fetch_add(1); y < end; y = next.fetch_add(1))
            row(y);
    };
    std::vector<std::thread> workers;
    for (unsigned t = 0; t < count; ++t)
        workers.emplace_back(work);
    for (std::thread& w : workers)
        w.join();
}

}  // namespace

Result PrepareConvergedSetup(const ConvergedInputs& inputs, const ConvergedSettings& settings,
                             core::FrameSetup* setup) {
    if (inputs.depthTexture == nullptr) return core::Fail(Status::NullArgument, "depthTexture");
    if (inputs.normals.enable && inputs.normalTexture == nullptr)
        return core::Fail(Status::NullArgument, "normalTexture is null but normals.enable is set");
    if (settings.directions == 0 || settings.steps == 0 || settings.sampleStride == 0) {
        return core::Fail(Status::ParameterOutOfRange,
                          "directions = %u, steps = %u, sampleStride = %u: each must be >= 1",
                          settings.directions, settings.steps, settings.sampleStride);
    }
    if (inputs.depth.viewport.enable)
        return core::Fail(Status::InvalidViewportDimensions,
                          "the converged estimator has no viewport");
    core::FrameDesc frame;
    frame.depth = inputs.depth;
    const reference::Image<float>& depth = *inputs.depthTexture;
    frame.depthTexture = TextureInfo{depth.width, depth.height, depth.sampleCount};
    frame.normals = inputs.normals;
    if (inputs.normalTexture != nullptr) {
        const auto& n = *inputs.normalTexture;
        frame.normalTexture = TextureInfo{n.width, n.height, n.sampleCount};
    }
    frame.outputTexture = TextureInfo{depth.width, depth.height, 1};
    return core::PrepareFrame(frame, AsParameters(settings), setup);
}

reference::Image<double> ConvergedRawAO(const core::FrameSetup& setup,
                                        const reference::Image<double>& viewDepth,
                                        const reference::Image<glm::dvec3>& normals,
                                        const ConvergedSettings& settings) {
    const int width = static_cast<int>(setup.width), height = static_cast<int>(setup.height);
    const int stride = static_cast<int>(settings.sampleStride);
    const int steps = static_cast<int>(settings.steps);
    const int directions = static_cast<int>(settings.directions);
    // The sample grid's size: ceil(full size / stride), as the reference's slices.
    const int gridWidth = (width + stride - 1) / stride,
              gridHeight = (height + stride - 1) / stride;
    const bool clampToBorder = settings.clampMode == DepthClampMode::ClampToBorder;
    reference::Image<double> out(setup.width, setup.height, 1, 1.0);

    // Exactly the reference's direction vectors for a zero jitter: (c * 1 - s * 0, s * 1 + c * 0).
    std::vector<double> dirX(directions), dirY(directions);
    for (int d = 0; d < directions; ++d) {
        const double angle = 2.0 * std::numbers::pi * d / directions;
        dirX[d] = std::cos(angle);
        dirY[d] = std::sin(angle);
    }

    ConvergedSettings::Rect rect{0, 0, setup.width, setup.height};
    if (settings.region) {
        rect = *settings.region;
        rect.x = std::min(rect.x, setup.width);
        rect.y = std::min(rect.y, setup.height);
        rect.width = std::min(rect.width, setup.width - rect.x);
        rect.height = std::min(rect.height, setup.height - rect.y);
    }
    const auto row = [&](uint32_t py) {
        const int y = static_cast<int>(py);
        for (int x = static_cast<int>(rect.x); x < static_cast<int>(rect.x + rect.width); ++x) {
            const double z = viewDepth.At(x, y);
            if (reference::IsSky(z)) continue;  // a sky centre is exactly 1
            const glm::dvec3 centre = reference::ViewPosition(setup, x, y, z);
            const glm::dvec3& normal = normals.At(x, y);
            const double radiusPixels = core::RadiusPixelsAt(setup, z);
            const double invRadius2 = 1.0 / (setup.radius * setup.radius);
            if (radiusPixels < 1.0) continue;  // nothing resolvable: unoccluded

            const int gx = x / stride, gy = y / stride, i = x % stride, j = y % stride;
            const double stepSize = (radiusPixels / stride) / (steps + 1);
            double smallScale = 0.0, largeScale = 0.0;
            for (int d = 0; d < directions; ++d) {
                double ray = 1.0;
                for (int step = 0; step < steps; ++step, ray += stepSize) {
                    const int sgx = gx + static_cast<int>(std::nearbyint(ray * dirX[d]));
                    const int sgy = gy + static_cast<int>(std::nearbyint(ray * dirY[d]));
                    const int sx = stride * sgx + i, sy = stride * sgy + j;
                    const bool offImage = sx < 0 || sy < 0 || sx >= width || sy >= height;
                    double term = 0.0;
                    if (!(offImage && clampToBorder)) {
                        // The nearest texel of the sample grid; past the image's last pixel
                        // (a size not a multiple of the stride) the edge pixel, as the slices do.
                        const int cx =
                            std::min(stride * std::clamp(sgx, 0, gridWidth - 1) + i, width - 1);
                        const int cy =
                            std::min(stride * std::clamp(sgy, 0, gridHeight - 1) + j, height - 1);
                        const double sz = viewDepth.At(cx, cy);
                        if (!reference::IsSky(sz)) {
                            term = SampleTerm(centre, normal,
                                              reference::ViewPosition(setup, sx, sy, sz),
                                              setup.bias, invRadius2);
                        }
                    }
                    (step == 0 ? smallScale : largeScale) += term;
                }
            }
            const double ao =
                (smallScale * setup.smallScaleWeight + largeScale * setup.largeScaleWeight) /
                (directions * steps);
            out.At(x, y) = Saturate(1.0 - 2.0 * ao);
        }
    };
    ForRows(rect.y, rect.y + rect.height, settings.threads, row);
    return out;
}

ConvergedResult RunConvergedEstimator(const ConvergedInputs& inputs,
                                      const ConvergedSettings& settings) {
    ConvergedResult out;
    out.result = PrepareConvergedSetup(inputs, settings, &out.setup);
    if (!out.result) return out;
    const core::FrameSetup& setup = out.setup;
    out.viewDepth = reference::LinearizeDepth(setup, inputs.depth.type, *inputs.depthTexture);
    out.normals = inputs.normals.enable ? reference::DecodeNormals(setup, *inputs.normalTexture)
                                        : reference::ReconstructNormals(setup, out.viewDepth);
    out.rawAO = ConvergedRawAO(setup, out.viewDepth, out.normals, settings);
    out.ao = reference::ApplyPower(setup, out.rawAO);
    return out;
}

}  // namespace hbao::groundtruth

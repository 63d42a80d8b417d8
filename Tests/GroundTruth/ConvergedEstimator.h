// The converged HBAO+ estimator (reference 2 of ../shared/DESIGN.md "Accuracy: three
// references"): the horizon-based estimator of ../shared/reference/ALGORITHM.md with many
// directions and steps, no jitter, no interleaving, at full resolution and without blur: the
// quantity HBAO+'s 8 directions x 4 or 8 steps approximate.
//
// It reuses the CPU reference wherever the reference has the piece: core::PrepareFrame for the
// projection analysis, radius in pixels and weights; reference::LinearizeDepth,
// ReconstructNormals / DecodeNormals, ViewPosition and ApplyPower. The per-sample term,
// saturate(dot(N, V) / |V| - Bias) * saturate(1 - |V|^2 / R^2), is written out again here only
// because the reference keeps it private to CoarseAO.cpp; the tests check that, configured as
// HBAO+ without jitter, this estimator equals the reference's CoarseAO exactly.
//
// Per pixel with view depth z (sky: exactly 1) and radius in pixels r = RadiusToScreen / z (under
// one pixel: exactly 1, as in HBAO+):
//   direction d of D: angle 2 pi d / D in pixel space (x right, y down), no rotation;
//   step size s = (r / stride) / (S + 1) texels of the sample grid, the ray starting at 1 texel;
//   sample k of S lands on the pixel centre + stride * round((1 + k s) * (cos, sin)) (rounded to
//   nearest, ties to even, as the reference rounds): its position is rebuilt from that pixel's
//   own depth;
//   AO = (SmallScaleAO * 2/(1-Bias) * sum of the first samples + LargeScaleAO / (1-Bias) * sum of
//   the others) / (D * S); result = saturate(1 - 2 AO) ^ PowerExponent.
// stride 1 samples the full-resolution pixel grid (the converged estimator). stride 4 is the grid
// of HBAO+'s deinterleaved pass (every offset a multiple of 4 pixels, so a sample reads the
// pixel's own slice, the nearest one 4 pixels away): with D = 8 and S = 4 or 8 it is HBAO+ with a
// zero jitter.
// Off-screen samples: clamp to edge reads the nearest texel of the sample grid (with stride 4,
// the nearest texel of the pixel's slice, as the reference does) and rebuilds the position at the
// sample's own coordinate; clamp to border makes them contribute 0. Either way they count in the
// normalisation. Not modelled (they are not part of the estimator): dual layer, foreground /
// background AO, the depth threshold, FP16 storage, the blur.
#pragma once

#include <hbao/HBAO.h>

#include <cstdint>
#include <optional>

#include <glm/vec3.hpp>

#include "Core/FrameSetup.h"
#include "Reference/Image.h"

namespace hbao::groundtruth {

struct ConvergedSettings {
    uint32_t directions = 64;
    uint32_t steps = 32;
    float radius = 1.0f;         // metres: Parameters::radius
    float bias = 0.0f;           // Parameters::bias (0 .. 0.5); 0 when compared with ground truth
    float powerExponent = 1.0f;  // 1 .. 4; 1 when compared with ground truth
    float smallScaleAO = 1.0f, largeScaleAO = 1.0f;
    DepthClampMode clampMode = DepthClampMode::ClampToEdge;
    uint32_t sampleStride = 1;  // 1: full resolution; 4: the deinterleaved pass's grid
    unsigned threads = 0;       // 0: std::thread::hardware_concurrency(); never changes the result
    // Only these pixels are estimated (the others stay 1); the whole image when empty.
    struct Rect {
        uint32_t x = 0, y = 0, width = 0, height = 0;
    };
    std::optional<Rect> region;
};

struct ConvergedInputs {
    DepthDesc depth;  // type, projection, metersToViewSpaceUnits (no viewport)
    const reference::Image<float>* depthTexture = nullptr;
    NormalDesc normals;  // given normals when enable, else rebuilt from depth like the reference
    const reference::Image<reference::Float4>* normalTexture = nullptr;
};

struct ConvergedResult {
    Result result;
    core::FrameSetup setup;
    reference::Image<double> viewDepth;    // reference::LinearizeDepth
    reference::Image<glm::dvec3> normals;  // reference::ReconstructNormals or DecodeNormals
    reference::Image<double> rawAO;        // saturate(1 - 2 AO), before the power exponent
    reference::Image<double> ao;           // after the power exponent
};

// Validates like the library (through core::PrepareFrame) and returns the frame's setup.
Result PrepareConvergedSetup(const ConvergedInputs& inputs, const ConvergedSettings& settings,
                             core::FrameSetup* setup);

// The estimator on view depths and normals already made: rawAO (before the power exponent).
reference::Image<double> ConvergedRawAO(const core::FrameSetup& setup,
                                        const reference::Image<double>& viewDepth,
                                        const reference::Image<glm::dvec3>& normals,
                                        const ConvergedSettings& settings);

// Everything: setup, linearisation, normals, the estimator, the power exponent.
ConvergedResult RunConvergedEstimator(const ConvergedInputs& inputs,
                                      const ConvergedSettings& settings);

}  // namespace hbao::groundtruth

// Everything the passes need for one frame, derived once from validated inputs and parameters:
// sizes, projection, linearisation, radius in pixels, weights, blur constants, the jitter table
// and the pass plan. In double precision: the CPU reference uses it as it is, and the GPU
// constants (FrameConstants.h) are these values rounded to float.
#pragma once

#include <hbao/HBAO.h>

#include <array>

#include "Core/FrameDesc.h"
#include "Core/Jitter.h"
#include "Core/PassPlan.h"
#include "Core/Projection.h"
#include "HBAOShared.h"

namespace hbao::core {

struct FrameSetup {
    // The processed rectangle of the depth texture (and of the output).
    uint32_t viewportX = 0, viewportY = 0, width = 0, height = 0;
    uint32_t quarterWidth = 0, quarterHeight = 0;

    ProjectionInfo projection;
    // Stored depth d -> d' = (d - depthRangeMin) / (depthRangeMax - depthRangeMin).
    double depthRangeMin = 0.0, depthRangeMax = 1.0;

    double radius = 0.0;                  // view-space units: Radius * MetersToViewSpaceUnits
    double radiusToScreen = 0.0;          // radius in pixels = radiusToScreen / k (k = z or 1)
    double backgroundRadiusPixels = 0.0;  // radius in pixels at BackgroundViewDepth
    double foregroundRadiusPixels = 0.0;  // radius in pixels at ForegroundViewDepth
    double bias = 0.0;
    double smallScaleWeight = 0.0;  // SmallScaleAO * 2 / (1 - Bias)
    double largeScaleWeight = 0.0;  // LargeScaleAO / (1 - Bias)
    uint32_t stepCount = 4;
    double powerExponent = 1.0;
    double depthThresholdMax = 0.0, depthThresholdSharpness = 0.0;

    uint32_t blurRadius = 0;
    double blurFalloff = 0.0;              // 1 / (2 sigma^2), sigma = (radius + 1) / 2
    double blurSharpness = 0.0;            // Blur.Sharpness / MetersToViewSpaceUnits
    double blurForegroundSharpness = 0.0;  // with the profile: scale * blurSharpness
    double blurProfileForegroundDepth = 0.0, blurProfileBackgroundDepth = 0.0;

    // Input normals: canonical view normal = normalize(normalMatrix * (texel * scale + bias)).
    double normalMatrix[3][3] = {};
    double normalDecodeScale = 1.0, normalDecodeBias = 0.0;

    const std::array<SliceJitter, kSliceCount>* jitters = nullptr;
    PassPlan plan;
};

// Validates the frame and the parameters, then derives the setup. Allocates nothing.
Result PrepareFrame(const FrameDesc& frame, const Parameters& parameters, FrameSetup* setup);

// The setup whose targets PreCreateTargets creates: a frame of `parameters` over a
// hardware-depth input of the views' size (with a second layer for dual layer, and normals when
// they are given), written as `views` says, on a backend with the capabilities in `backend` (its
// computeWrites* and classifiesTiles fields; the rest is ignored). A RenderAO of such a view then
// finds its targets made.
Result PreparePreCreateFrame(const Parameters& parameters, const PreCreateDesc& views,
                             const FrameDesc& backend, FrameSetup* setup);

// The most full-resolution pixels a projected radius reaches, after the background and foreground
// scaling: 2^22, so that a sample's offset stays under 2^20 + 1 slice texels, far past any image
// the library takes (a bounded sample is off the image exactly when the unbounded one is) and well
// inside the 2^22 within which the GPU's rounding by addition is exact. A radius gets there only
// when huge or at a tiny depth; bounding it once per pixel spares the GPU a clamp per sample.
inline constexpr double kMaxRadiusPixels = HBAO_MAX_RADIUS_PIXELS;

// The view depth that a projected radius in pixels drops to radiusPixels at, used to turn the
// radius-in-pixels rule into a per-tile test.
inline double RadiusPixelsAt(const FrameSetup& setup, double viewDepth) {
    return setup.projection.orthographic ? setup.radiusToScreen : setup.radiusToScreen / viewDepth;
}

}  // namespace hbao::core

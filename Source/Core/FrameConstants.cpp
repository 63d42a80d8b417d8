#include "Core/FrameConstants.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace hbao::core {
namespace {

// Rounded to float, saturating at the largest float: some shader compilers assume finite
// constants, and valid inputs reach values past it (the radius in pixels at a background depth of
// 1e-45, a far plane at infinity).
float F(double value) {
    return static_cast<float>(std::clamp(value, -double{FLT_MAX}, double{FLT_MAX}));
}

shader::vec3 Row(const double (&row)[3]) {
    return shader::vec3{F(row[0]), F(row[1]), F(row[2])};
}

}  // namespace

void BuildFrameConstants(const FrameSetup& s, const OutputDesc& output,
                         shader::HBAOFrameConstants* c) {
    const ProjectionInfo& p = s.projection;
    c->fullSize = {F(s.width), F(s.height)};
    c->invFullSize = {F(1.0 / s.width), F(1.0 / s.height)};
    c->quarterSize = {F(s.quarterWidth), F(s.quarterHeight)};
    c->invQuarterSize = {F(1.0 / s.quarterWidth), F(1.0 / s.quarterHeight)};
    c->viewportOrigin = {s.viewportX, s.viewportY};
    c->outputSampleCount = s.plan.features.outputSampleCount;
    c->stepCount = s.stepCount;
    // Standard depth: sky when d' >= 1; reversed: when -d' >= -0, i.e. d' <= 0.
    const double skySign = p.reversedZ ? -1.0 : 1.0;
    const double skyDepth = p.reversedZ ? 0.0 : 1.0;
    // The linearisation is expanded around the far end (d' = skyDepth): scale * (d' - skyDepth)
    // + value there. Near the far plane the plain scale * d' + offset cancels two large terms in
    // float; this form keeps the far-away depths, where it matters most, to an ulp or two.
    c->depthScale = F(p.depthScale);
    c->depthAtSky = F(p.depthScale * skyDepth + p.depthOffset);
    c->depthRangeMin = F(s.depthRangeMin);
    c->invDepthRangeSpan = F(1.0 / (s.depthRangeMax - s.depthRangeMin));
    c->skySign = F(skySign);
    c->skyThreshold = F(skySign * skyDepth);
    c->farViewDepth = F(p.farPlane);
    c->minViewDepth = F(p.orthographic ? -FLT_MAX : 0.0);
    c->uvToViewScale = {F(p.uvToViewScale[0]), F(p.uvToViewScale[1])};
    c->uvToViewOffset = {F(p.uvToViewOffset[0]), F(p.uvToViewOffset[1])};
    c->radiusSquared = F(s.radius * s.radius);
    c->invRadiusSquared = F(1.0 / (s.radius * s.radius));
    c->radiusToScreen = F(s.radiusToScreen);
    c->bias = F(s.bias);
    c->smallScaleWeight = F(s.smallScaleWeight);
    c->largeScaleWeight = F(s.largeScaleWeight);
    c->powerExponent = F(s.powerExponent);
    c->sampleWeight = F(1.0 / (kDirectionCount * s.stepCount));
    c->backgroundRadiusPixels = F(s.backgroundRadiusPixels);
    c->foregroundRadiusPixels = F(s.foregroundRadiusPixels);
    c->thresholdMaxViewDepth = F(s.depthThresholdMax);
    c->thresholdSharpness = F(s.depthThresholdSharpness);
    c->blurFalloff = F(s.blurFalloff);
    c->blurSharpness = F(s.blurSharpness);
    c->blurForegroundSharpness = F(s.blurForegroundSharpness);
    c->blurRadius = F(s.blurRadius);
    const double profileSpan = s.blurProfileBackgroundDepth - s.blurProfileForegroundDepth;
    c->profileForegroundDepth = F(s.blurProfileForegroundDepth);
    c->profileBackgroundDepth = F(s.blurProfileBackgroundDepth);
    c->profileInvSpan = F(profileSpan > 0.0 ? 1.0 / profileSpan : 0.0);
    c->padding0 = 0.0f;
    c->normalRow0 = Row(s.normalMatrix[0]);
    c->normalDecodeScale = F(s.normalDecodeScale);
    c->normalRow1 = Row(s.normalMatrix[1]);
    c->normalDecodeBias = F(s.normalDecodeBias);
    c->normalRow2 = Row(s.normalMatrix[2]);
    c->padding1 = 0.0f;
    const float* k = output.customBlend.constantColor;
    c->blendConstant = shader::vec4{k[0], k[1], k[2], k[3]};
    const TileGrid tiles = TileGridFor(s.width, s.height);
    c->tileGrid = {tiles.x, tiles.y};
    c->tileCount = tiles.Count();
    c->padding2 = 0;
    for (int i = 0; i < kSliceCount; ++i) {
        const SliceJitter& j = (*s.jitters)[i];
        shader::HBAOSliceJitter& out = c->sliceJitter[i];
        for (int row = 0; row < kDirectionCount / 2; ++row) {
            const auto& a = j.directions[2 * row];
            const auto& b = j.directions[2 * row + 1];
            out.directionPairs[row] = shader::vec4{F(a[0]), F(a[1]), F(b[0]), F(b[1])};
        }
        out.startOffset = F(j.startOffset);
        out.padding0 = out.padding1 = out.padding2 = 0.0f;
    }
}

}  // namespace hbao::core

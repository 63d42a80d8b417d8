#include "Core/FrameConstants.h"

#include <cfloat>
#include <cmath>

namespace hbao::core {
namespace {

shader::vec4 Vec4(double x, double y, double z, double w) {
    return shader::vec4{static_cast<float>(x), static_cast<float>(y), static_cast<float>(z),
                        static_cast<float>(w)};
}

// Infinities are sent as the largest float: some shader compilers assume finite constants.
double Finite(double value) {
    return std::isfinite(value) ? value : (value > 0 ? FLT_MAX : -FLT_MAX);
}

}  // namespace

void BuildFrameConstants(const FrameSetup& s, const OutputDesc& output,
                         shader::HBAOFrameConstants* c) {
    const ProjectionInfo& p = s.projection;
    c->fullResolution = Vec4(s.width, s.height, 1.0 / s.width, 1.0 / s.height);
    c->quarterResolution =
        Vec4(s.quarterWidth, s.quarterHeight, 1.0 / s.quarterWidth, 1.0 / s.quarterHeight);
    c->viewportOrigin =
        shader::uvec4{s.viewportX, s.viewportY, s.plan.features.outputSampleCount, s.stepCount};
    // Standard depth: sky when d' >= 1; reversed: when -d' >= -0, i.e. d' <= 0.
    const double skySign = p.reversedZ ? -1.0 : 1.0;
    const double skyDepth = p.reversedZ ? 0.0 : 1.0;
    // The linearisation is expanded around the far end (d' = skyDepth): scale * (d' - skyDepth)
    // + value there. Near the far plane the plain scale * d' + offset cancels two large terms in
    // float; this form keeps the far-away depths, where it matters most, to an ulp or two.
    c->depthLinearize = Vec4(p.depthScale, p.depthScale * skyDepth + p.depthOffset, s.depthRangeMin,
                             1.0 / (s.depthRangeMax - s.depthRangeMin));
    c->depthSky =
        Vec4(skySign, skySign * skyDepth, Finite(p.farPlane), p.orthographic ? -FLT_MAX : 0.0);
    c->uvToView =
        Vec4(p.uvToViewScale[0], p.uvToViewScale[1], p.uvToViewOffset[0], p.uvToViewOffset[1]);
    c->aoRadius = Vec4(s.radius * s.radius, 1.0 / (s.radius * s.radius), s.radiusToScreen, s.bias);
    c->aoWeights = Vec4(s.smallScaleWeight, s.largeScaleWeight, s.powerExponent,
                        1.0 / (kDirectionCount * s.stepCount));
    c->aoDepthScaling = Vec4(s.backgroundRadiusPixels, s.foregroundRadiusPixels,
                             s.depthThresholdMax, s.depthThresholdSharpness);
    c->blur = Vec4(s.blurFalloff, s.blurSharpness, s.blurForegroundSharpness, s.blurRadius);
    const double profileSpan = s.blurProfileBackgroundDepth - s.blurProfileForegroundDepth;
    c->blurProfile = Vec4(s.blurProfileForegroundDepth, s.blurProfileBackgroundDepth,
                          profileSpan > 0.0 ? 1.0 / profileSpan : 0.0, 0.0);
    c->normalMatrix0 =
        Vec4(s.normalMatrix[0][0], s.normalMatrix[0][1], s.normalMatrix[0][2], s.normalDecodeScale);
    c->normalMatrix1 =
        Vec4(s.normalMatrix[1][0], s.normalMatrix[1][1], s.normalMatrix[1][2], s.normalDecodeBias);
    c->normalMatrix2 = Vec4(s.normalMatrix[2][0], s.normalMatrix[2][1], s.normalMatrix[2][2], 0.0);
    const float* k = output.customBlend.constantColor;
    c->blendConstant = Vec4(k[0], k[1], k[2], k[3]);
    const TileGrid tiles = TileGridFor(s.width, s.height);
    c->tiles = shader::uvec4{tiles.x, tiles.y, tiles.Count(), 0};
    for (int i = 0; i < kSliceCount; ++i) {
        const SliceJitter& j = (*s.jitters)[i];
        c->sliceJitter[i] = Vec4(j.cosAngle, j.sinAngle, j.startOffset, 0.0);
    }
}

}  // namespace hbao::core

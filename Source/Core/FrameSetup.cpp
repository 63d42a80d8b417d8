#include "Core/FrameSetup.h"

#include <cmath>

#include "Core/ResultBuilder.h"
#include "Core/Validation.h"

namespace hbao::core {

Result PrepareFrame(const FrameDesc& frame, const Parameters& parameters, FrameSetup* setup) {
    if (setup == nullptr) return Fail(Status::NullArgument, "setup is null");
    Result result = ValidateParameters(parameters);
    if (!result) return result;
    result = ValidateFrameDesc(frame, parameters);
    if (!result) return result;
    FrameSetup s;
    result = AnalyzeProjection(frame.depth.projection, &s.projection);
    if (!result) return result;

    const Viewport& vp = frame.depth.viewport;
    s.viewportX = vp.enable ? vp.topLeftX : 0;
    s.viewportY = vp.enable ? vp.topLeftY : 0;
    s.width = vp.enable ? vp.width : frame.depthTexture.width;
    s.height = vp.enable ? vp.height : frame.depthTexture.height;
    s.quarterWidth = DivideRoundingUp(s.width, 4);
    s.quarterHeight = DivideRoundingUp(s.height, 4);
    if (frame.depth.type == DepthType::HardwareDepthsSubRange) {
        s.depthRangeMin = vp.minDepth;
        s.depthRangeMax = vp.maxDepth;
    }

    const double metersToView = frame.depth.metersToViewSpaceUnits;
    const bool ortho = s.projection.orthographic;
    s.radius = static_cast<double>(parameters.radius) * metersToView;
    s.radiusToScreen = s.radius * s.projection.verticalScale * 0.5 * s.height;
    if (parameters.backgroundAO.enable && !ortho) {
        s.backgroundRadiusPixels = RadiusPixelsAt(s, parameters.backgroundAO.backgroundViewDepth);
    }
    if (parameters.foregroundAO.enable && !ortho) {
        s.foregroundRadiusPixels = RadiusPixelsAt(s, parameters.foregroundAO.foregroundViewDepth);
    }
    s.bias = parameters.bias;
    s.smallScaleWeight = parameters.smallScaleAO * 2.0 / (1.0 - s.bias);
    s.largeScaleWeight = parameters.largeScaleAO / (1.0 - s.bias);
    s.stepCount = static_cast<uint32_t>(parameters.stepCount);
    s.powerExponent = parameters.powerExponent;
    if (parameters.depthThreshold.enable) {
        s.depthThresholdMax = parameters.depthThreshold.maxViewDepth;
        s.depthThresholdSharpness = parameters.depthThreshold.sharpness;
    }

    if (parameters.blur.enable) {
        s.blurRadius = static_cast<uint32_t>(parameters.blur.radius);
        const double sigma = (s.blurRadius + 1) * 0.5;
        s.blurFalloff = 1.0 / (2.0 * sigma * sigma);
        s.blurSharpness = parameters.blur.sharpness / metersToView;
        const BlurSharpnessProfile& profile = parameters.blur.sharpnessProfile;
        s.blurForegroundSharpness = s.blurSharpness;
        if (profile.enable) {
            s.blurForegroundSharpness = profile.foregroundSharpnessScale * s.blurSharpness;
            s.blurProfileForegroundDepth = profile.foregroundViewDepth;
            s.blurProfileBackgroundDepth = profile.backgroundViewDepth;
        }
    }

    if (frame.normals.enable) {
        const ColumnVectorMatrix m = ReadMatrix(frame.normals.worldToView);
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                s.normalMatrix[r][c] = s.projection.axisSign[r] * m.p[r][c];
        s.normalDecodeScale = frame.normals.decodeScale;
        s.normalDecodeBias = frame.normals.decodeBias;
    }
    s.jitters = &SliceJitters();

    FeatureSwitches features;
    features.depthType = frame.depth.type;
    features.orthographic = ortho;
    features.dualLayer = parameters.enableDualLayerAO;
    features.inputNormals = frame.normals.enable;
    features.fp16Depth = parameters.depthStorage == DepthStorage::FP16;
    features.clampToBorder = parameters.depthClampMode == DepthClampMode::ClampToBorder;
    features.stepCount = s.stepCount;
    features.foregroundAO = parameters.foregroundAO.enable && !ortho;
    features.backgroundAO = parameters.backgroundAO.enable && !ortho;
    features.depthThreshold = parameters.depthThreshold.enable;
    features.blurRadius = s.blurRadius;
    features.blurSharpnessProfile =
        parameters.blur.enable && parameters.blur.sharpnessProfile.enable;
    features.renderMask = frame.output.renderMask;
    features.blendMode = frame.output.blendMode;
    features.outputSampleCount = frame.outputTexture.sampleCount;
    features.computeWritesMultisampledOutput = frame.computeWritesMultisampledOutput;
    features.computeWritesOutput = frame.computeWritesOutput;
    features.classifiesTiles = frame.classifiesTiles;
    features.fusedBlur = frame.fusedBlur;
    features.computePasses = frame.computePasses;
    s.plan = BuildPassPlan(features, s.width, s.height);

    *setup = s;
    return Success();
}

Result PreparePreCreateFrame(const Parameters& parameters, const PreCreateDesc& views,
                             const FrameDesc& backend, FrameSetup* setup) {
    const uint32_t viewportWidth = views.viewportWidth, viewportHeight = views.viewportHeight;
    Result result = ValidateParameters(parameters);
    if (!result) return result;
    if (viewportWidth == 0 || viewportHeight == 0) {
        return Fail(Status::InvalidViewportDimensions, "viewport %ux%u", viewportWidth,
                    viewportHeight);
    }
    FrameDesc frame;
    // Any valid perspective projection: the targets do not depend on it (a standard-depth
    // projection with near 1 and far 100, row-major P).
    const float n = 1.0f, f = 100.0f;
    const float perspective[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, f / (f - n), -n * f / (f - n),
                                   0, 0, 1, 0};
    for (int i = 0; i < 16; ++i)
        frame.depth.projection.matrix.m[i] = perspective[i];
    frame.depth.projection.matrix.layout = MatrixLayout::RowMajor;
    frame.computeWritesMultisampledOutput = backend.computeWritesMultisampledOutput;
    frame.computeWritesOutput = backend.computeWritesOutput;
    frame.classifiesTiles = backend.classifiesTiles;
    frame.fusedBlur = backend.fusedBlur;
    frame.computePasses = backend.computePasses;
    frame.depthTexture = TextureInfo{viewportWidth, viewportHeight, 1};
    frame.outputTexture = frame.depthTexture;
    frame.hasSecondDepth = parameters.enableDualLayerAO;
    frame.secondDepthTexture = frame.depthTexture;
    frame.output = views.output;
    frame.outputTexture.sampleCount = views.outputSampleCount;
    frame.normals.enable = views.inputNormals;
    frame.normalTexture = frame.depthTexture;
    return PrepareFrame(frame, parameters, setup);
}

}  // namespace hbao::core

#include "Core/ShaderVariants.h"

namespace hbao::core {

void FillSwitchValues(const FeatureSwitches& f, int32_t (&values)[kSwitchCount]) {
    values[0] = static_cast<int32_t>(f.depthType);
    values[1] = f.orthographic;
    values[2] = f.dualLayer;
    values[3] = f.clampToBorder;
    values[4] = static_cast<int32_t>(f.stepCount);
    values[5] = f.foregroundAO;
    values[6] = f.backgroundAO;
    values[7] = f.depthThreshold;
    values[8] = static_cast<int32_t>(f.blurRadius);
    values[9] = f.blurSharpnessProfile;
    values[10] = f.inputNormals;
    values[11] = static_cast<int32_t>(f.blendMode);
    values[12] = static_cast<int32_t>(f.renderMask);
    values[kSwitchWriteOutput] = 0;
    values[kSwitchBlurAxis] = 0;
    values[15] = static_cast<int32_t>(f.outputSampleCount);
    values[16] = f.fp16Depth;
}

void SetPassSwitches(const PlannedPass& pass, int32_t (&values)[kSwitchCount]) {
    values[kSwitchWriteOutput] = pass.writesOutput;
    values[kSwitchBlurAxis] = pass.kind == PassKind::BlurY ? 1 : 0;
}

PassShader ShaderFor(PassKind kind) {
    switch (kind) {
        case PassKind::LinearizeDepth:
            return {"LinearizeDepth", false, true};
        case PassKind::ReconstructNormals:
            return {"ReconstructNormals", false, false};
        case PassKind::CoarseAO:
            return {"CoarseAO", false, true};
        case PassKind::ReinterleaveAO:
            return {"ReinterleaveAO", true, false};
        case PassKind::BlurX:
        case PassKind::BlurY:
            return {"BlurAO", true, false};
        case PassKind::DebugNormals:
            return {"DebugNormals", true, true};
        case PassKind::DeinterleaveDepth:  // the reference's step: LinearizeDepth writes the slices
        case PassKind::Composite:
            return {nullptr, false, false};
    }
    return {nullptr, false, false};
}

}  // namespace hbao::core

#include "Core/ShaderVariants.h"

#include <cstdio>
#include <cstring>
#include <type_traits>

namespace hbao::core {

const SwitchInfo (&Switches())[kSwitchCount] {
#define HBAO_SWITCH_INFO(id, type, name, value) \
    SwitchInfo{id, #name, std::is_same_v<type, bool>, static_cast<int32_t>(value)},
    static constexpr SwitchInfo kSwitches[kSwitchCount] = {
        HBAO_SPECIALISED_SWITCHES(HBAO_SWITCH_INFO)};
#undef HBAO_SWITCH_INFO
    return kSwitches;
}

SwitchValues DefaultSwitchValues() {
    SwitchValues v{};
    for (uint32_t i = 0; i < kSwitchCount; ++i)
        v.values[i] = Switches()[i].defaultValue;
    return v;
}

SwitchValues PassSwitchValues(const FeatureSwitches& f, const PlannedPass& pass) {
    SwitchValues v{};
    v[SwitchId::HBAO_DEPTH_TYPE] = static_cast<int32_t>(f.depthType);
    v[SwitchId::HBAO_ORTHOGRAPHIC] = f.orthographic;
    v[SwitchId::HBAO_DUAL_LAYER] = f.dualLayer;
    v[SwitchId::HBAO_CLAMP_TO_BORDER] = f.clampToBorder;
    v[SwitchId::HBAO_STEP_COUNT] = static_cast<int32_t>(f.stepCount);
    v[SwitchId::HBAO_FOREGROUND_AO] = f.foregroundAO;
    v[SwitchId::HBAO_BACKGROUND_AO] = f.backgroundAO;
    v[SwitchId::HBAO_DEPTH_THRESHOLD] = f.depthThreshold;
    v[SwitchId::HBAO_BLUR_RADIUS] = static_cast<int32_t>(f.blurRadius);
    v[SwitchId::HBAO_SHARPNESS_PROFILE] = f.blurSharpnessProfile;
    v[SwitchId::HBAO_INPUT_NORMALS] = f.inputNormals;
    v[SwitchId::HBAO_BLEND_MODE] = static_cast<int32_t>(f.blendMode);
    v[SwitchId::HBAO_RENDER_MASK] = static_cast<int32_t>(f.renderMask);
    v[SwitchId::HBAO_WRITE_OUTPUT] = pass.writesOutput;
    v[SwitchId::HBAO_BLUR_AXIS] = pass.kind == PassKind::BlurY    ? 1
                                  : pass.kind == PassKind::BlurXY ? 2
                                                                  : 0;
    v[SwitchId::HBAO_OUTPUT_SAMPLES] = static_cast<int32_t>(f.outputSampleCount);
    v[SwitchId::HBAO_FP16_DEPTH] = f.fp16Depth;
    return v;
}

namespace {

PassShader Module(const char* name) {
#define HBAO_MODULE_INFO(module, reads, stores) \
    if (std::strcmp(name, #module) == 0) return PassShader{#module, (reads) != 0, (stores) != 0};
    HBAO_SHADER_MODULES(HBAO_MODULE_INFO)
#undef HBAO_MODULE_INFO
    return PassShader{nullptr, false, false};
}

}  // namespace

PassShader ShaderFor(PassKind kind) {
    switch (kind) {
        case PassKind::LinearizeDepth:
            return Module("LinearizeDepth");
        case PassKind::ReconstructNormals:
            return Module("ReconstructNormals");
        case PassKind::CoarseAO:
            return Module("CoarseAO");
        case PassKind::ReinterleaveAO:
            return Module("ReinterleaveAO");
        case PassKind::BlurX:
        case PassKind::BlurY:
        case PassKind::BlurXY:
            return Module("BlurAO");
        case PassKind::DebugNormals:
            return Module("DebugNormals");
        case PassKind::Composite:
            return PassShader{nullptr, false, false};
    }
    return PassShader{nullptr, false, false};
}

void ShaderVariantName(const PassShader& shader, const char* outputFormat, bool msaaInput,
                       bool msaaOutput, char (&name)[kVariantNameSize]) {
    std::snprintf(name, sizeof(name), "%s%s%s%s%s", shader.name, shader.outputVariant ? "_" : "",
                  shader.outputVariant ? outputFormat : "",
                  shader.inputVariant && msaaInput ? "_msin" : "",
                  shader.outputVariant && msaaOutput ? "_msout" : "");
}

}  // namespace hbao::core

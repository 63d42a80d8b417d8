// Parameter and frame validation on any parameters and frame description: ValidateParameters and
// PrepareFrame refuse with a status and a detail, or accept a frame whose setup and GPU constants
// are all finite and whose passes cover the viewport. PreCreateTargets' setup likewise.
#include <hbao/HBAO.h>
#include <hbao/ParameterRanges.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>

#include "Core/FrameConstants.h"
#include "Core/FrameSetup.h"
#include "FuzzCheck.h"
#include "FuzzInputs.h"
#include "HBAOShared.h"

namespace {

using hbao::fuzz::AnyEnum;
using hbao::fuzz::AnyFloat;
using hbao::fuzz::AnySize;
using hbao::fuzz::FloatNear;

// Fills every field through the parameter table, so a field added to Parameters is fuzzed too:
// floats near their range's ends or anywhere, enums mostly valid, bools either way.
hbao::Parameters AnyParameters(FuzzedDataProvider& in) {
    hbao::Parameters p;
    for (const hbao::ParameterRange& range : hbao::ParameterRanges()) {
        if (!in.ConsumeBool()) continue;  // keep the default
        switch (range.type) {
            case hbao::ParameterType::Bool:
                range.set(p, in.ConsumeBool() ? 1.0 : 0.0);
                break;
            case hbao::ParameterType::Enum:
                range.set(p, in.ConsumeIntegralInRange<int>(0, 7) == 0
                                 ? in.ConsumeIntegral<uint32_t>()
                                 : range.values[in.ConsumeIntegralInRange<size_t>(
                                       0, range.values.size() - 1)]);
                break;
            case hbao::ParameterType::Float: {
                const double ends[] = {range.low, range.high, range.defaultValue};
                range.set(p, FloatNear(in, static_cast<float>(in.PickValueInArray(ends))));
                break;
            }
        }
    }
    return p;
}

hbao::TextureInfo AnyTexture(FuzzedDataProvider& in, const hbao::TextureInfo& like) {
    hbao::TextureInfo t = like;
    if (in.ConsumeIntegralInRange<int>(0, 3) == 0) {
        t.width = AnySize(in);
        t.height = AnySize(in);
    }
    if (in.ConsumeIntegralInRange<int>(0, 3) == 0) {
        t.sampleCount = in.ConsumeBool() ? in.ConsumeIntegral<uint32_t>()
                                         : 1u << in.ConsumeIntegralInRange<int>(0, 7);
    }
    return t;
}

void AnyMatrix(FuzzedDataProvider& in, hbao::Matrix4* m) {
    m->layout = AnyEnum<hbao::MatrixLayout>(in, 2);
    for (int disturbed = in.ConsumeIntegralInRange<int>(0, 4); disturbed > 0; --disturbed)
        m->m[in.ConsumeIntegralInRange<int>(0, 15)] = AnyFloat(in);
}

hbao::core::FrameDesc AnyFrame(FuzzedDataProvider& in) {
    hbao::core::FrameDesc frame;
    hbao::DepthDesc& depth = frame.depth;
    depth.type = AnyEnum<hbao::DepthType>(in, 3);
    depth.projection = hbao::fuzz::AnyProjection(in);
    depth.metersToViewSpaceUnits = FloatNear(in, 1.0f);
    const hbao::TextureInfo size{AnySize(in), AnySize(in), 1};
    frame.depthTexture = AnyTexture(in, size);
    hbao::Viewport& vp = depth.viewport;
    vp.enable = in.ConsumeBool();
    if (vp.enable) {
        vp.topLeftX = in.ConsumeIntegralInRange<uint32_t>(0, size.width);
        vp.topLeftY = in.ConsumeIntegralInRange<uint32_t>(0, size.height);
        vp.width = in.ConsumeBool() ? size.width - vp.topLeftX : AnySize(in);
        vp.height = in.ConsumeBool() ? size.height - vp.topLeftY : AnySize(in);
    }
    vp.minDepth = FloatNear(in, 0.0f);
    vp.maxDepth = FloatNear(in, 1.0f);
    frame.hasSecondDepth = in.ConsumeBool();
    frame.secondDepthTexture = AnyTexture(in, frame.depthTexture);
    frame.normals.enable = in.ConsumeBool();
    frame.normalTexture = AnyTexture(in, frame.depthTexture);
    AnyMatrix(in, &frame.normals.worldToView);
    frame.normals.decodeScale = FloatNear(in, 2.0f);
    frame.normals.decodeBias = FloatNear(in, -1.0f);
    hbao::OutputDesc& output = frame.output;
    output.blendMode = AnyEnum<hbao::BlendMode>(in, 3);
    output.renderMask = AnyEnum<hbao::RenderMask>(in, 5);
    hbao::CustomBlendState& blend = output.customBlend;
    blend.blendEnable = in.ConsumeBool();
    blend.srcColorFactor = AnyEnum<hbao::BlendFactor>(in, 12);
    blend.dstColorFactor = AnyEnum<hbao::BlendFactor>(in, 12);
    blend.colorOp = AnyEnum<hbao::BlendOp>(in, 5);
    blend.srcAlphaFactor = AnyEnum<hbao::BlendFactor>(in, 12);
    blend.dstAlphaFactor = AnyEnum<hbao::BlendFactor>(in, 12);
    blend.alphaOp = AnyEnum<hbao::BlendOp>(in, 5);
    blend.writeMask = in.ConsumeIntegralInRange<int>(0, 7) == 0
                          ? in.ConsumeIntegral<uint32_t>()
                          : in.ConsumeIntegralInRange(0u, 15u);
    for (float& k : blend.constantColor)
        k = FloatNear(in, 0.5f);
    frame.outputTexture = AnyTexture(in, frame.depthTexture);
    frame.computeWritesMultisampledOutput = in.ConsumeBool();
    frame.computeWritesOutput = in.ConsumeBool();
    frame.classifiesTiles = in.ConsumeBool();
    return frame;
}

void CheckResult(const hbao::Result& r, const char* call) {
    FUZZ_CHECK(std::memchr(r.detail, '\0', sizeof(r.detail)) != nullptr, "%s: detail not ended",
               call);
    FUZZ_CHECK(static_cast<int32_t>(r.status) >= 0 && r.status < hbao::Status::Count,
               "%s: status %d", call, static_cast<int>(r.status));
    if (!r.Ok()) {
        FUZZ_CHECK(r.detail[0] != '\0', "%s: %s without a detail", call,
                   hbao::StatusName(r.status));
    }
}

// Every float the shaders read is finite (FrameConstants.cpp sends infinities as the largest
// float for the same reason: shader compilers may assume finite constants).
void CheckConstants(const hbao::shader::HBAOFrameConstants& c, const hbao::OutputDesc& output) {
    const std::pair<const char*, float> values[] = {
        {"fullSize.x", c.fullSize.x},
        {"fullSize.y", c.fullSize.y},
        {"invFullSize.x", c.invFullSize.x},
        {"invFullSize.y", c.invFullSize.y},
        {"quarterSize.x", c.quarterSize.x},
        {"quarterSize.y", c.quarterSize.y},
        {"invQuarterSize.x", c.invQuarterSize.x},
        {"invQuarterSize.y", c.invQuarterSize.y},
        {"depthScale", c.depthScale},
        {"depthAtSky", c.depthAtSky},
        {"depthRangeMin", c.depthRangeMin},
        {"invDepthRangeSpan", c.invDepthRangeSpan},
        {"skySign", c.skySign},
        {"skyThreshold", c.skyThreshold},
        {"farViewDepth", c.farViewDepth},
        {"minViewDepth", c.minViewDepth},
        {"uvToViewScale.x", c.uvToViewScale.x},
        {"uvToViewScale.y", c.uvToViewScale.y},
        {"uvToViewOffset.x", c.uvToViewOffset.x},
        {"uvToViewOffset.y", c.uvToViewOffset.y},
        {"radiusSquared", c.radiusSquared},
        {"invRadiusSquared", c.invRadiusSquared},
        {"radiusToScreen", c.radiusToScreen},
        {"bias", c.bias},
        {"smallScaleWeight", c.smallScaleWeight},
        {"largeScaleWeight", c.largeScaleWeight},
        {"powerExponent", c.powerExponent},
        {"sampleWeight", c.sampleWeight},
        {"backgroundRadiusPixels", c.backgroundRadiusPixels},
        {"foregroundRadiusPixels", c.foregroundRadiusPixels},
        {"thresholdMaxViewDepth", c.thresholdMaxViewDepth},
        {"thresholdSharpness", c.thresholdSharpness},
        {"blurFalloff", c.blurFalloff},
        {"blurSharpness", c.blurSharpness},
        {"blurForegroundSharpness", c.blurForegroundSharpness},
        {"blurRadius", c.blurRadius},
        {"profileForegroundDepth", c.profileForegroundDepth},
        {"profileBackgroundDepth", c.profileBackgroundDepth},
        {"profileInvSpan", c.profileInvSpan},
        {"normalRow0.x", c.normalRow0.x},
        {"normalRow0.y", c.normalRow0.y},
        {"normalRow0.z", c.normalRow0.z},
        {"normalDecodeScale", c.normalDecodeScale},
        {"normalRow1.x", c.normalRow1.x},
        {"normalRow1.y", c.normalRow1.y},
        {"normalRow1.z", c.normalRow1.z},
        {"normalDecodeBias", c.normalDecodeBias},
        {"normalRow2.x", c.normalRow2.x},
        {"normalRow2.y", c.normalRow2.y},
        {"normalRow2.z", c.normalRow2.z},
    };
    for (const auto& [name, value] : values)
        FUZZ_CHECK(std::isfinite(value), "constant %s = %g", name, static_cast<double>(value));
    // Only a custom blend reads its constant colour (and only then is it validated).
    if (output.blendMode == hbao::BlendMode::Custom) {
        const float k[] = {c.blendConstant.x, c.blendConstant.y, c.blendConstant.z,
                           c.blendConstant.w};
        for (int i = 0; i < 4; ++i)
            FUZZ_CHECK(std::isfinite(k[i]), "blendConstant[%d] = %g", i, static_cast<double>(k[i]));
    }
}

void CheckSetup(const hbao::core::FrameSetup& s, const hbao::OutputDesc& output) {
    FUZZ_CHECK(s.width > 0 && s.height > 0, "setup %ux%u", s.width, s.height);
    FUZZ_CHECK(uint64_t{s.quarterWidth} * 4 >= s.width && uint64_t{s.quarterHeight} * 4 >= s.height,
               "quarter %ux%u of %ux%u", s.quarterWidth, s.quarterHeight, s.width, s.height);
    const hbao::core::PassPlan& plan = s.plan;
    FUZZ_CHECK(plan.count > 0 && plan.count <= hbao::core::PassPlan::kMaxPasses, "%u passes",
               plan.count);
    FUZZ_CHECK(plan.passes[plan.count - 1].writesOutput, "the last pass writes no output");
    for (uint32_t i = 0; i < plan.count; ++i) {
        const hbao::core::PlannedPass& pass = plan.passes[i];
        // The workgroups each pass is dispatched in (PassPlan.cpp).
        const hbao::core::WorkgroupShape g = hbao::core::WorkgroupShapeOf(pass.kind);
        const uint64_t across = g.x, down = g.y, slices = g.z;
        FUZZ_CHECK(
            pass.width > 0 && pass.height > 0 && pass.groups[0] * across >= pass.width &&
                pass.groups[1] * down >= pass.height && pass.groups[2] * slices >= pass.layers,
            "%s: %ux%ux%u texels in %ux%ux%u groups", hbao::core::PassName(pass.kind), pass.width,
            pass.height, pass.layers, pass.groups[0], pass.groups[1], pass.groups[2]);
    }
    if (plan.tileCount > 0) {
        const hbao::core::TileGrid tiles = hbao::core::TileGridFor(s.width, s.height);
        // A grid of more tiles than 32 bits count saturates (no device holds its targets).
        const uint64_t count = std::min<uint64_t>(uint64_t{tiles.x} * tiles.y, UINT32_MAX);
        FUZZ_CHECK(uint64_t{tiles.x} * HBAO_TILE_SIZE >= s.width &&
                       uint64_t{tiles.y} * HBAO_TILE_SIZE >= s.height && count == plan.tileCount,
                   "%u tiles (%ux%u) for %ux%u", plan.tileCount, tiles.x, tiles.y, s.width,
                   s.height);
    }
    hbao::shader::HBAOFrameConstants constants;
    hbao::core::BuildFrameConstants(s, output, &constants);
    CheckConstants(constants, output);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    FuzzedDataProvider in(data, size);
    const hbao::Parameters parameters = AnyParameters(in);
    const hbao::core::FrameDesc frame = AnyFrame(in);

    const hbao::Result valid = hbao::ValidateParameters(parameters);
    CheckResult(valid, "ValidateParameters");
    hbao::core::FrameSetup setup;
    const hbao::Result prepared = hbao::core::PrepareFrame(frame, parameters, &setup);
    CheckResult(prepared, "PrepareFrame");
    if (!valid.Ok()) {
        FUZZ_CHECK(
            prepared.status == valid.status && std::strcmp(prepared.detail, valid.detail) == 0,
            "PrepareFrame: %s (%s) where ValidateParameters refused with %s (%s)",
            hbao::StatusName(prepared.status), prepared.detail, hbao::StatusName(valid.status),
            valid.detail);
    }
    if (prepared.Ok()) CheckSetup(setup, frame.output);

    hbao::PreCreateDesc views;
    views.viewportWidth = AnySize(in);
    views.viewportHeight = AnySize(in);
    views.output = frame.output;
    views.outputSampleCount = frame.outputTexture.sampleCount;
    views.inputNormals = frame.normals.enable;
    hbao::core::FrameSetup preCreate;
    const hbao::Result planned =
        hbao::core::PreparePreCreateFrame(parameters, views, frame, &preCreate);
    CheckResult(planned, "PreparePreCreateFrame");
    if (planned.Ok()) CheckSetup(preCreate, views.output);
    return 0;
}

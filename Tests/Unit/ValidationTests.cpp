// Every status code that bad input can cause, each reached by a real bad input, with the field
// named in the detail; every parameter accepted at the ends of its range; and the parameter table
// that validation and the integrations read ranges and defaults from.
#include <gtest/gtest.h>
#include <hbao/ParameterRanges.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <ostream>
#include <set>
#include <string>

#include "Core/FrameSetup.h"
#include "Core/Validation.h"
#include "Core/VersionCheck.h"
#include "ProceduralScene.h"

namespace hbao {
namespace {

core::FrameDesc ValidFrame() {
    const scenes::Camera camera =
        scenes::LookAt(scenes::Convention::D3D, {0, 2, -4}, {0, 0, 2}, 60, 1.5, 0.1, 100);
    core::FrameDesc f;
    f.depth.projection = scenes::ToProjection(camera);
    f.depthTexture = TextureInfo{96, 64, 1};
    f.secondDepthTexture = TextureInfo{96, 64, 1};
    f.normalTexture = TextureInfo{96, 64, 1};
    f.normals.worldToView = scenes::ToMatrix4(camera.view);
    f.outputTexture = TextureInfo{96, 64, 1};
    return f;
}

struct BadInputCase {
    const char* name;
    std::function<void(core::FrameDesc&, Parameters&)> mutate;
    Status status;
    const char* detail;
};

// gtest prints parameters in test names; the name is what a reader wants.
void PrintTo(const BadInputCase& c, std::ostream* os) {
    *os << c.name;
}

class BadInput : public ::testing::TestWithParam<BadInputCase> {};

TEST_P(BadInput, GetsItsOwnStatusNamingTheField) {
    const BadInputCase& c = GetParam();
    core::FrameDesc frame = ValidFrame();
    Parameters parameters;
    core::FrameSetup setup;
    ASSERT_TRUE(core::PrepareFrame(frame, parameters, &setup).Ok()) << "the valid frame";
    c.mutate(frame, parameters);
    const Result r = core::PrepareFrame(frame, parameters, &setup);
    EXPECT_EQ(r.status, c.status) << StatusName(r.status) << ": " << r.detail;
    EXPECT_NE(std::string(r.detail).find(c.detail), std::string::npos) << r.detail;
}

const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();
using F = core::FrameDesc;
using P = Parameters;

INSTANTIATE_TEST_SUITE_P(
    EveryStatus, BadInput,
    ::testing::Values(
        BadInputCase{"RadiusNaN", [](F&, P& p) { p.radius = kNaN; }, Status::ParameterNotFinite,
                     "parameters.radius"},
        BadInputCase{"RadiusZero", [](F&, P& p) { p.radius = 0.0f; },
                     Status::ParameterOutOfRange, "parameters.radius"},
        BadInputCase{"RadiusNegative", [](F&, P& p) { p.radius = -1.0f; },
                     Status::ParameterOutOfRange, "parameters.radius"},
        BadInputCase{"BiasAbove", [](F&, P& p) { p.bias = 0.51f; }, Status::ParameterOutOfRange,
                     "parameters.bias"},
        BadInputCase{"BiasNegative", [](F&, P& p) { p.bias = -0.01f; },
                     Status::ParameterOutOfRange, "parameters.bias"},
        BadInputCase{"SmallScaleAbove", [](F&, P& p) { p.smallScaleAO = 2.01f; },
                     Status::ParameterOutOfRange, "smallScaleAO"},
        BadInputCase{"LargeScaleInf", [](F&, P& p) { p.largeScaleAO = kInf; },
                     Status::ParameterNotFinite, "largeScaleAO"},
        BadInputCase{"PowerBelow", [](F&, P& p) { p.powerExponent = 0.99f; },
                     Status::ParameterOutOfRange, "powerExponent"},
        BadInputCase{"PowerAbove", [](F&, P& p) { p.powerExponent = 4.01f; },
                     Status::ParameterOutOfRange, "powerExponent"},
        BadInputCase{"ForegroundDepthZero",
                     [](F&, P& p) {
                         p.foregroundAO.enable = true;
                         p.foregroundAO.foregroundViewDepth = 0.0f;
                     },
                     Status::ParameterOutOfRange, "foregroundViewDepth"},
        BadInputCase{"BackgroundDepthNaN",
                     [](F&, P& p) {
                         p.backgroundAO.enable = true;
                         p.backgroundAO.backgroundViewDepth = kNaN;
                     },
                     Status::ParameterNotFinite, "backgroundViewDepth"},
        BadInputCase{"DepthStorageEnum",
                     [](F&, P& p) { p.depthStorage = static_cast<DepthStorage>(5); },
                     Status::InvalidEnumValue, "depthStorage"},
        BadInputCase{"ClampModeEnum",
                     [](F&, P& p) { p.depthClampMode = static_cast<DepthClampMode>(5); },
                     Status::InvalidEnumValue, "depthClampMode"},
        BadInputCase{"ThresholdMaxDepthZero",
                     [](F&, P& p) {
                         p.depthThreshold.enable = true;
                         p.depthThreshold.maxViewDepth = 0.0f;
                     },
                     Status::ParameterOutOfRange, "maxViewDepth"},
        BadInputCase{"ThresholdSharpnessNegative",
                     [](F&, P& p) {
                         p.depthThreshold.enable = true;
                         p.depthThreshold.maxViewDepth = 10.0f;
                         p.depthThreshold.sharpness = -1.0f;
                     },
                     Status::ParameterOutOfRange, "depthThreshold.sharpness"},
        BadInputCase{"BlurRadiusThree",
                     [](F&, P& p) { p.blur.radius = static_cast<BlurRadius>(3); },
                     Status::InvalidEnumValue, "blur.radius"},
        BadInputCase{"BlurSharpnessAbove", [](F&, P& p) { p.blur.sharpness = 16.5f; },
                     Status::ParameterOutOfRange, "blur.sharpness"},
        BadInputCase{"ProfileDepthsInverted",
                     [](F&, P& p) {
                         p.blur.sharpnessProfile.enable = true;
                         p.blur.sharpnessProfile.foregroundViewDepth = 5.0f;
                         p.blur.sharpnessProfile.backgroundViewDepth = 5.0f;
                     },
                     Status::ParameterOutOfRange, "sharpnessProfile.backgroundViewDepth"},
        BadInputCase{"StepCountSix", [](F&, P& p) { p.stepCount = static_cast<StepCount>(6); },
                     Status::InvalidEnumValue, "stepCount"},
        BadInputCase{"DepthTypeEnum",
                     [](F& f, P&) { f.depth.type = static_cast<DepthType>(3); },
                     Status::InvalidEnumValue, "depth.type"},
        BadInputCase{"MetersToViewNaN",
                     [](F& f, P&) { f.depth.metersToViewSpaceUnits = kNaN; },
                     Status::InvalidMetersToViewSpaceUnits, "metersToViewSpaceUnits"},
        BadInputCase{"MetersToViewNegative",
                     [](F& f, P&) { f.depth.metersToViewSpaceUnits = -2.0f; },
                     Status::InvalidMetersToViewSpaceUnits, "metersToViewSpaceUnits"},
        BadInputCase{"DepthTextureEmpty", [](F& f, P&) { f.depthTexture.width = 0; },
                     Status::InvalidDepthTextureResolution, "depthTexture"},
        BadInputCase{"DepthSamplesThree", [](F& f, P&) { f.depthTexture.sampleCount = 3; },
                     Status::InvalidDepthTextureSampleCount, "sampleCount = 3"},
        BadInputCase{"ViewDepthsMultisampled",
                     [](F& f, P&) {
                         f.depth.type = DepthType::ViewDepths;
                         f.depthTexture.sampleCount = 4;
                     },
                     Status::InvalidDepthTextureSampleCount, "single-sample"},
        BadInputCase{"ViewportEmpty",
                     [](F& f, P&) {
                         f.depth.viewport.enable = true;
                         f.depth.viewport.width = 0;
                         f.depth.viewport.height = 10;
                     },
                     Status::InvalidViewportDimensions, "depth.viewport is 0x10"},
        BadInputCase{"ViewportOutside",
                     [](F& f, P&) {
                         f.depth.viewport = Viewport{true, 50, 10, 47, 20, 0.0f, 1.0f};
                     },
                     Status::InvalidViewportDimensions, "reaches outside"},
        BadInputCase{"ViewportOverflows",
                     [](F& f, P&) {
                         f.depth.viewport = Viewport{true, 0xFFFFFFF0u, 0, 0x20, 20, 0.0f, 1.0f};
                     },
                     Status::InvalidViewportDimensions, "reaches outside"},
        BadInputCase{"SubRangeInverted",
                     [](F& f, P&) {
                         f.depth.type = DepthType::HardwareDepthsSubRange;
                         f.depth.viewport.minDepth = 0.8f;
                         f.depth.viewport.maxDepth = 0.2f;
                     },
                     Status::InvalidViewportDepthRange, "minDepth = 0.8"},
        BadInputCase{"SubRangeAboveOne",
                     [](F& f, P&) {
                         f.depth.type = DepthType::HardwareDepthsSubRange;
                         f.depth.viewport.maxDepth = 1.5f;
                     },
                     Status::InvalidViewportDepthRange, "maxDepth = 1.5"},
        BadInputCase{"ProjectionNaN",
                     [](F& f, P&) { f.depth.projection.matrix.m[5] = kNaN; },
                     Status::InvalidProjectionMatrix, "m[5]"},
        BadInputCase{"DualLayerWithoutSecond",
                     [](F&, P& p) { p.enableDualLayerAO = true; },
                     Status::NoSecondLayerProvided, "secondDepthTexture is missing"},
        BadInputCase{"SecondLayerSize",
                     [](F& f, P& p) {
                         p.enableDualLayerAO = true;
                         f.hasSecondDepth = true;
                         f.secondDepthTexture.height = 63;
                     },
                     Status::InvalidSecondDepthTextureResolution, "96x63"},
        // The original reported this one with the resolution code; ours has its own.
        BadInputCase{"SecondLayerSamples",
                     [](F& f, P& p) {
                         p.enableDualLayerAO = true;
                         f.hasSecondDepth = true;
                         f.secondDepthTexture.sampleCount = 2;
                     },
                     Status::InvalidSecondDepthTextureSampleCount, "sampleCount = 2"},
        BadInputCase{"NormalSize",
                     [](F& f, P&) {
                         f.normals.enable = true;
                         f.normalTexture.width = 48;
                     },
                     Status::InvalidNormalTextureResolution, "normalTexture is 48x64"},
        BadInputCase{"NormalSamples",
                     [](F& f, P&) {
                         f.normals.enable = true;
                         f.normalTexture.sampleCount = 4;
                     },
                     Status::InvalidNormalTextureSampleCount, "normalTexture.sampleCount = 4"},
        BadInputCase{"NormalDecodeNaN",
                     [](F& f, P&) {
                         f.normals.enable = true;
                         f.normals.decodeScale = kNaN;
                     },
                     Status::ParameterNotFinite, "normals.decodeScale"},
        BadInputCase{"WorldToViewSingular",
                     [](F& f, P&) {
                         f.normals.enable = true;
                         for (float& v : f.normals.worldToView.m) v = 0.0f;
                         f.normals.worldToView.m[15] = 1.0f;
                     },
                     Status::InvalidWorldToViewMatrix, "singular"},
        BadInputCase{"WorldToViewInf",
                     [](F& f, P&) {
                         f.normals.enable = true;
                         f.normals.worldToView.m[3] = kInf;
                     },
                     Status::InvalidWorldToViewMatrix, "m[3] is not finite"},
        BadInputCase{"BlendModeEnum",
                     [](F& f, P&) { f.output.blendMode = static_cast<BlendMode>(8); },
                     Status::InvalidEnumValue, "output.blendMode"},
        BadInputCase{"RenderMaskEnum",
                     [](F& f, P&) { f.output.renderMask = static_cast<RenderMask>(8); },
                     Status::InvalidEnumValue, "output.renderMask"},
        BadInputCase{"CustomBlendFactor",
                     [](F& f, P&) {
                         f.output.blendMode = BlendMode::Custom;
                         f.output.customBlend.dstColorFactor = static_cast<BlendFactor>(40);
                     },
                     Status::InvalidCustomBlendState, "blend factor"},
        BadInputCase{"CustomBlendMask",
                     [](F& f, P&) {
                         f.output.blendMode = BlendMode::Custom;
                         f.output.customBlend.writeMask = 0x1F;
                     },
                     Status::InvalidCustomBlendState, "writeMask"},
        BadInputCase{"CustomBlendConstant",
                     [](F& f, P&) {
                         f.output.blendMode = BlendMode::Custom;
                         f.output.customBlend.constantColor[2] = kNaN;
                     },
                     Status::InvalidCustomBlendState, "constantColor[2]"},
        BadInputCase{"OutputTooSmall", [](F& f, P&) { f.outputTexture.width = 95; },
                     Status::InvalidOutputTextureResolution, "outputTexture is 95x64"},
        BadInputCase{"OutputSamples", [](F& f, P&) { f.outputTexture.sampleCount = 0; },
                     Status::InvalidOutputTextureSampleCount, "sampleCount = 0"}),
    [](const auto& testInfo) { return std::string(testInfo.param.name); });

// A disabled feature's fields are not looked at: a half-configured feature that is off must not
// stop a frame.
TEST(Validation, DisabledFeaturesAreNotValidated) {
    core::FrameDesc frame = ValidFrame();
    frame.normalTexture = TextureInfo{1, 1, 8};       // normals off
    frame.secondDepthTexture = TextureInfo{1, 1, 8};  // dual layer off
    Parameters p;
    p.foregroundAO.foregroundViewDepth = kNaN;
    p.backgroundAO.backgroundViewDepth = -1.0f;
    p.depthThreshold.maxViewDepth = kNaN;
    p.blur.enable = false;
    p.blur.sharpness = 100.0f;
    core::FrameSetup setup;
    const Result r = core::PrepareFrame(frame, p, &setup);
    EXPECT_TRUE(r.Ok()) << r.detail;
}

TEST(Validation, RangeEndsAreAccepted) {
    const core::FrameDesc frame = ValidFrame();
    core::FrameSetup setup;
    for (float bias : {0.0f, 0.5f}) {
        for (float scale : {0.0f, 2.0f}) {
            for (float power : {1.0f, 4.0f}) {
                for (float sharpness : {0.0f, 16.0f}) {
                    Parameters p;
                    p.bias = bias;
                    p.smallScaleAO = scale;
                    p.largeScaleAO = scale;
                    p.powerExponent = power;
                    p.blur.sharpness = sharpness;
                    p.radius = std::numeric_limits<float>::min();
                    const Result r = core::PrepareFrame(frame, p, &setup);
                    EXPECT_TRUE(r.Ok()) << r.detail;
                }
            }
        }
    }
    Parameters p;
    p.stepCount = StepCount::Eight;
    p.blur.radius = BlurRadius::Two;
    p.depthThreshold = DepthThreshold{true, 1e-3f, 0.0f};
    p.blur.sharpnessProfile = BlurSharpnessProfile{true, 0.0f, 0.0f, 1e-3f};
    EXPECT_TRUE(core::PrepareFrame(frame, p, &setup).Ok());
}

TEST(Validation, CustomHeapNeedsBothFunctions) {
    CustomHeap heap;
    EXPECT_TRUE(core::ValidateCustomHeap(heap).Ok()) << "no heap: operator new and delete";
    heap.allocate = [](size_t bytes, size_t, void*) -> void* { return ::operator new(bytes); };
    Result r = core::ValidateCustomHeap(heap);
    EXPECT_EQ(r.status, Status::NullArgument);
    EXPECT_NE(std::string(r.detail).find("heap.deallocate is null"), std::string::npos);
    heap.deallocate = [](void* p, void*) { ::operator delete(p); };
    EXPECT_TRUE(core::ValidateCustomHeap(heap).Ok());
    heap.allocate = nullptr;
    r = core::ValidateCustomHeap(heap);
    EXPECT_NE(std::string(r.detail).find("heap.allocate is null"), std::string::npos);
}

// The shader variants follow the inputs and parameters, and features without effect are off.
TEST(Validation, FeatureSwitchesFollowTheFrame) {
    core::FrameDesc frame = ValidFrame();
    Parameters p;
    p.foregroundAO = ForegroundAO{true, 2.0f};
    p.backgroundAO = BackgroundAO{true, 50.0f};
    p.depthThreshold = DepthThreshold{true, 80.0f, 10.0f};
    p.depthStorage = DepthStorage::FP32;
    p.depthClampMode = DepthClampMode::ClampToBorder;
    p.stepCount = StepCount::Eight;
    p.blur.radius = BlurRadius::Two;
    p.enableDualLayerAO = true;
    frame.hasSecondDepth = true;
    frame.normals.enable = true;
    core::FrameSetup setup;
    ASSERT_TRUE(core::PrepareFrame(frame, p, &setup).Ok());
    const core::FeatureSwitches& f = setup.plan.features;
    EXPECT_TRUE(f.foregroundAO && f.backgroundAO && f.depthThreshold && f.dualLayer &&
                f.inputNormals && f.clampToBorder);
    EXPECT_FALSE(f.fp16Depth);
    EXPECT_FALSE(f.orthographic);
    EXPECT_EQ(f.stepCount, 8u);
    EXPECT_EQ(f.blurRadius, 2u);
    EXPECT_GT(setup.foregroundRadiusPixels, setup.backgroundRadiusPixels);

    // Orthographic projections do not shrink with distance: foreground/background have no effect.
    const auto ortho =
        scenes::LookAt(scenes::Convention::Orthographic, {0, 5, -5}, {0, 0, 0}, 0, 1.5, 0.1, 20);
    frame.depth.projection = scenes::ToProjection(ortho);
    ASSERT_TRUE(core::PrepareFrame(frame, p, &setup).Ok());
    EXPECT_TRUE(setup.plan.features.orthographic);
    EXPECT_FALSE(setup.plan.features.foregroundAO);
    EXPECT_FALSE(setup.plan.features.backgroundAO);
    p.blur.enable = false;
    ASSERT_TRUE(core::PrepareFrame(frame, p, &setup).Ok());
    EXPECT_EQ(setup.plan.features.blurRadius, 0u);
}

TEST(Validation, NullSetupIsRefused) {
    EXPECT_EQ(core::PrepareFrame(ValidFrame(), Parameters{}, nullptr).status, Status::NullArgument);
}

TEST(Validation, ViewportSubRectangleIsAccepted) {
    core::FrameDesc frame = ValidFrame();
    frame.depth.viewport = Viewport{true, 10, 5, 86, 59, 0.25f, 0.75f};
    frame.depth.type = DepthType::HardwareDepthsSubRange;
    core::FrameSetup setup;
    ASSERT_TRUE(core::PrepareFrame(frame, Parameters{}, &setup).Ok());
    EXPECT_EQ(setup.width, 86u);
    EXPECT_EQ(setup.height, 59u);
    EXPECT_EQ(setup.quarterWidth, 22u);
    EXPECT_EQ(setup.quarterHeight, 15u);
    EXPECT_DOUBLE_EQ(setup.depthRangeMin, 0.25);
    EXPECT_DOUBLE_EQ(setup.depthRangeMax, 0.75);
}

// Parameters.h's initialisers and the table's defaults are written apart: each must equal the
// other, and a default must be storable, and valid wherever validation reads it by default.
TEST(ParameterTable, DefaultsAreTheStructsAndLieInTheirRanges) {
    const Parameters defaults;
    ASSERT_EQ(ParameterRanges().size(), kParameterCount);
    for (uint32_t i = 0; i < kParameterCount; ++i) {
        const auto id = static_cast<ParameterId>(i);
        const ParameterRange* range = FindParameterRange(id);
        ASSERT_NE(range, nullptr) << i;
        EXPECT_EQ(range->id, id) << range->path;
        EXPECT_EQ(&ParameterRanges()[i], range) << range->path;
        const double value = range->get(defaults);
        EXPECT_EQ(value, range->defaultValue) << range->path;
        EXPECT_LE(value, range->high) << range->path;
        EXPECT_TRUE(IsLowOpenWhereStored(*range) ? value > range->low : value >= range->low)
            << range->path;
        if (range->type == ParameterType::Enum) {
            EXPECT_NE(std::find(range->values.begin(), range->values.end(), value),
                      range->values.end())
                << range->path;
        }
        if (IsParameterInUse(defaults, id) && range->type == ParameterType::Float) {
            EXPECT_TRUE(range->lowOpen ? value > range->low : value >= range->low) << range->path;
        }
    }
    EXPECT_EQ(FindParameterRange(ParameterId::None), nullptr);
    EXPECT_TRUE(ValidateParameters(defaults).Ok());
}

// The view depths that must be > 0 once their feature is on default to 0.
void GiveEnabledFeaturesTheirDepths(Parameters& p) {
    if (p.depthThreshold.enable) p.depthThreshold.maxViewDepth = 10.0f;
    if (p.foregroundAO.enable) p.foregroundAO.foregroundViewDepth = 1.0f;
    if (p.backgroundAO.enable) p.backgroundAO.backgroundViewDepth = 1.0f;
}

// Turns on every feature the field belongs to, so that validation reads it.
Parameters WithFieldInUse(ParameterId id) {
    Parameters p;
    for (const ParameterRange* gate = FindParameterRange(FindParameterRange(id)->enabledBy);
         gate != nullptr; gate = FindParameterRange(gate->enabledBy)) {
        gate->set(p, 1.0);
    }
    GiveEnabledFeaturesTheirDepths(p);
    EXPECT_TRUE(IsParameterInUse(p, id));
    EXPECT_TRUE(ValidateParameters(p).Ok()) << FindParameterRange(id)->path;
    return p;
}

// Validation refuses just outside each bound of the table and accepts each end that is included,
// naming the field, for every field.
TEST(ParameterTable, ValidationFollowsEveryEntry) {
    for (const ParameterRange& range : ParameterRanges()) {
        SCOPED_TRACE(range.path);
        const auto check = [&](double value, Status expected) {
            Parameters p = WithFieldInUse(range.id);
            range.set(p, value);
            if (range.type == ParameterType::Bool) GiveEnabledFeaturesTheirDepths(p);
            const Result r = ValidateParameters(p);
            EXPECT_EQ(r.status, expected) << value << ": " << r.detail;
            if (!r.Ok()) {
                EXPECT_EQ(std::string(r.detail).find(range.path), 0u) << r.detail;
            }
        };
        switch (range.type) {
            case ParameterType::Bool:
                check(0.0, Status::Ok);
                check(1.0, Status::Ok);
                break;
            case ParameterType::Enum:
                // Every value from the lowest to one past the highest is accepted exactly when
                // the table lists it.
                for (uint32_t v = static_cast<uint32_t>(range.low);
                     v <= static_cast<uint32_t>(range.high) + 1; ++v) {
                    const bool listed = std::find(range.values.begin(), range.values.end(), v) !=
                                        range.values.end();
                    check(v, listed ? Status::Ok : Status::InvalidEnumValue);
                }
                break;
            case ParameterType::Float: {
                const double low = std::nextafter(static_cast<float>(range.low), -1e30f);
                check(range.low, range.lowOpen ? Status::ParameterOutOfRange : Status::Ok);
                check(low, Status::ParameterOutOfRange);
                if (range.high < kUnboundedParameter) {
                    check(range.high, Status::Ok);
                    check(std::nextafter(static_cast<float>(range.high),
                                         std::numeric_limits<float>::infinity()),
                          Status::ParameterOutOfRange);
                }
                check(std::numeric_limits<double>::quiet_NaN(), Status::ParameterNotFinite);
                break;
            }
        }
    }
}

// A value just past a bound prints as itself, not rounded onto the bound it crosses, and the
// bounds print as the table holds them.
TEST(ParameterTable, RefusalsPrintTheExactValueAndBounds) {
    Parameters p;
    p.bias = std::nextafter(0.5f, 1.0f);
    EXPECT_STREQ(ValidateParameters(p).detail, "parameters.bias = 0.50000006 is outside [0, 0.5]");
    p = Parameters{};
    p.radius = std::numeric_limits<float>::max();
    EXPECT_STREQ(ValidateParameters(p).detail,
                 "parameters.radius = 3.4028235e+38 is outside (0, 3.4e+38]");
    p = Parameters{};
    p.bias = -std::numeric_limits<float>::denorm_min();
    EXPECT_STREQ(ValidateParameters(p).detail, "parameters.bias = -1e-45 is outside [0, 0.5]");
}

// The blur's foreground sharpness, ForegroundScale * blur.sharpness / metersToViewSpaceUnits,
// must be a finite float (kMaxBlurSharpness says why): the scale is bounded by the largest float
// over the largest sharpness, and a frame whose metersToViewSpaceUnits carries the sharpness past
// it is refused, naming the fields and the bound.
TEST(ParameterTable, BlurSharpnessStaysAFiniteFloat) {
    Parameters p;
    p.blur.sharpnessProfile = BlurSharpnessProfile{true, 1e38f, 0.0f, 1.0f};
    EXPECT_STREQ(ValidateParameters(p).detail,
                 "parameters.blur.sharpnessProfile.foregroundSharpnessScale = 1e+38 is outside "
                 "[0, 1e+10]");
    p.blur.sharpnessProfile.foregroundSharpnessScale =
        static_cast<float>(kMaxBlurSharpnessForegroundScale);
    EXPECT_TRUE(ValidateParameters(p).Ok());
    EXPECT_EQ(double{p.blur.sharpnessProfile.foregroundSharpnessScale},
              kMaxBlurSharpnessForegroundScale)
        << "the bound is a float";
    core::FrameDesc frame = ValidFrame();
    core::FrameSetup setup;
    EXPECT_TRUE(core::PrepareFrame(frame, p, &setup).Ok());
    frame.depth.metersToViewSpaceUnits = 1e-30f;
    Result r = core::PrepareFrame(frame, p, &setup);
    EXPECT_EQ(r.status, Status::ParameterOutOfRange);
    EXPECT_EQ(std::string(r.detail).find("parameters.blur.sharpness * "
                                         "blur.sharpnessProfile.foregroundSharpnessScale / "
                                         "depth.metersToViewSpaceUnits = "),
              0u)
        << r.detail;
    EXPECT_NE(std::string(r.detail).find("exceeds the largest float, 3.4028234663852886e+38"),
              std::string::npos)
        << r.detail;
    p = Parameters{};
    frame.depth.metersToViewSpaceUnits = 1e-38f;
    r = core::PrepareFrame(frame, p, &setup);
    EXPECT_EQ(r.status, Status::ParameterOutOfRange);
    EXPECT_NE(std::string(r.detail).find("parameters.blur.sharpness / "
                                         "depth.metersToViewSpaceUnits"),
              std::string::npos)
        << r.detail;
    p.blur.enable = false;
    EXPECT_TRUE(core::PrepareFrame(frame, p, &setup).Ok()) << "no blur, no sharpness";
}

// The refusals read as they always have: the field, the value and the accepted range or values.
TEST(ParameterTable, RefusalsSayTheFieldAndTheRange) {
    Parameters p;
    p.bias = 0.7f;
    EXPECT_STREQ(ValidateParameters(p).detail, "parameters.bias = 0.7 is outside [0, 0.5]");
    p = Parameters{};
    p.radius = 0.0f;
    EXPECT_STREQ(ValidateParameters(p).detail, "parameters.radius = 0 is outside (0, 3.4e+38]");
    p = Parameters{};
    p.blur.sharpnessProfile = BlurSharpnessProfile{true, 4.0f, 5.0f, 5.0f};
    EXPECT_STREQ(
        ValidateParameters(p).detail,
        "parameters.blur.sharpnessProfile.backgroundViewDepth = 5 is outside (5, 3.4e+38]");
    p = Parameters{};
    p.stepCount = static_cast<StepCount>(6);
    EXPECT_STREQ(ValidateParameters(p).detail, "parameters.stepCount = 6 (4 or 8)");
    // A feature inside a disabled one is not read either.
    p = Parameters{};
    p.blur.enable = false;
    p.blur.sharpnessProfile = BlurSharpnessProfile{true, -1.0f, -1.0f, -1.0f};
    EXPECT_FALSE(IsParameterInUse(p, ParameterId::BlurSharpnessProfileBackgroundViewDepth));
    EXPECT_TRUE(ValidateParameters(p).Ok());
}

TEST(Status, EveryCodeHasADistinctNameAndAMessage) {
    std::set<std::string> names;
    for (int32_t i = 0; i < static_cast<int32_t>(Status::Count); ++i) {
        const Status s = static_cast<Status>(i);
        EXPECT_TRUE(names.insert(StatusName(s)).second) << StatusName(s);
        EXPECT_EQ(std::string(StatusMessage(s)).back(), '.') << "a whole sentence";
    }
    EXPECT_STREQ(StatusName(static_cast<Status>(-1)), "UnknownStatus");
    EXPECT_STREQ(StatusName(Status::Count), "UnknownStatus");
    EXPECT_STREQ(StatusName(Status::InvalidProjectionMatrix), "InvalidProjectionMatrix");
}

TEST(Version, LibraryMatchesHeadersAndRefusesOtherMinorVersions) {
    const Version library = GetLibraryVersion();
    EXPECT_EQ(library.major, kHeaderVersion.major);
    EXPECT_EQ(library.minor, kHeaderVersion.minor);
    EXPECT_EQ(library.patch, kHeaderVersion.patch);
    EXPECT_TRUE(core::CheckHeaderVersion(kHeaderVersion).Ok());
    Version patch = kHeaderVersion;
    patch.patch += 1;
    EXPECT_TRUE(core::CheckHeaderVersion(patch).Ok());
    Version minor = kHeaderVersion;
    minor.minor += 1;
    const Result r = core::CheckHeaderVersion(minor);
    EXPECT_EQ(r.status, Status::VersionMismatch);
    EXPECT_NE(std::string(r.detail).find("headerVersion"), std::string::npos);
}

}  // namespace
}  // namespace hbao

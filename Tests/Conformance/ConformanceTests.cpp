// Every GPU backend against the CPU reference, end to end and pass by pass (wherever the backend
// exposes its internal targets), through BackendUnderTest: Vulkan on lavapipe with the validation
// layer, GL on llvmpipe with KHR_debug on its compute path, its fragment path forced and its
// fragment path on a GL 3.2 context. Any validation or debug message fails the test. Tolerances
// (Tests/Unit/ConformanceChecks.h): |GPU - reference| <= 1/255 on at least 99.9 % of values and
// <= 4/255 everywhere, with FP32 and FP16 depth storage alike: the shaders round a slice depth to
// FP16 as the reference does (ties to even), so no driver's store rounding is left to allow for.
// Each case prints its figures.
#include <gtest/gtest.h>
#include <hbao/ParameterRanges.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <tuple>
#include <vector>

#include "../Unit/ConformanceChecks.h"
#include "../Unit/ReferenceHarness.h"
#include "BackendUnderTest.h"
#include "Reference/Passes.h"
#ifdef HBAO_DXBC_TABLE
#include "Core/ShaderVariants.h"
#include "DXBCShaders.h"
#endif

namespace hbao::testing {
namespace {

using core::TargetId;
using reference::Float4;
using scenes::Convention;

// One RenderAO of a case, on the GPU and the reference.
struct CaseRun {
    std::string name;
    scenes::Scene scene = scenes::Courtyard();
    scenes::Camera camera;
    uint32_t width = 96, height = 64;
    Parameters parameters;
    RunOptions options;
    OutputFormat outputFormat = OutputFormat::RGBA32F;
    uint32_t inputSamples = 1;   // > 1: an R32F multisampled depth whose samples 1.. are wrong
    uint32_t outputSamples = 1;  // > 1: a multisampled output, every sample checked
};

struct Case {
    std::string name;
    std::vector<CaseRun> runs;
};

scenes::Camera Courtyard(Convention c, double aspect) {
    return scenes::LookAt(c, {-2, 3, -6}, {0, 1, 4}, 60, aspect, 0.1, 100);
}

Parameters Fp32() {
    Parameters p;
    p.radius = 2.5f;
    p.depthStorage = DepthStorage::FP32;
    return p;
}

CaseRun Named(const char* name, Convention convention) {
    CaseRun r;
    r.name = name;
    r.camera = Courtyard(convention, 1.5);
    r.parameters = Fp32();
    return r;
}

// The cases, each one RenderAO or a short sequence of them. The first group is run with the
// Courtyard seen in several conventions at 96x64; the second with the GL convention.
std::vector<Case> MakeCases() {
    std::vector<Case> cases;
    const auto add = [&cases](const char* name, std::vector<CaseRun> runs) {
        cases.push_back({name, std::move(runs)});
    };
    add("DefaultsWithFp32Storage", {Named("defaults-fp32", Convention::D3D)});
    {
        CaseRun c = Named("steps8-blur2-profile", Convention::Vulkan);
        c.parameters.stepCount = StepCount::Eight;
        c.parameters.blur.radius = BlurRadius::Two;
        c.parameters.blur.sharpness = 8.0f;
        c.parameters.blur.sharpnessProfile = BlurSharpnessProfile{true, 3.0f, 2.0f, 20.0f};
        add("EightStepsBlurTwoSharpnessProfile", {c});
    }
    {
        // Sharpness 0: a plain Gaussian across depth edges, where sky taps still weigh nothing
        // (the compute passes weigh them by arithmetic, with the sharpness raised above 0 for it).
        CaseRun c = Named("blur-sharpness-zero", Convention::Vulkan);
        c.parameters.blur.sharpness = 0.0f;
        add("BlurSharpnessZero", {c});
    }
    {
        CaseRun c = Named("noblur-multiply", Convention::GL);
        c.parameters.blur.enable = false;
        c.parameters.powerExponent = 3.0f;
        c.options.output.blendMode = BlendMode::MultiplyRGB;
        add("NoBlurMultiplyBlend", {c});
    }
    {
        CaseRun c;
        c.name = "dual-layer";
        c.scene = scenes::FigureBeforeWall();
        c.camera = scenes::LookAt(Convention::D3D, {0, 0.6, -1}, {0, 0.4, 6}, 60, 1.5, 0.1, 100);
        c.parameters = Fp32();
        c.parameters.radius = 1.5f;
        c.parameters.enableDualLayerAO = true;
        c.options.provideSecondLayer = true;
        add("DualLayerFigureBeforeWall", {c});
    }
    {
        CaseRun c = Named("normals-fg-bg-threshold-border", Convention::ReversedZ);
        c.parameters.foregroundAO = ForegroundAO{true, 6.0f};
        c.parameters.backgroundAO = BackgroundAO{true, 12.0f};
        c.parameters.depthThreshold = DepthThreshold{true, 20.0f, 3.0f};
        c.parameters.depthClampMode = DepthClampMode::ClampToBorder;
        c.options.inputNormals = true;
        add("InputNormalsAndDepthFeatures", {c});
    }
    {
        CaseRun c;
        c.name = "ortho-view-depths";
        c.camera =
            scenes::LookAt(Convention::Orthographic, {-6, 6, -6}, {0, 0, 3}, 0, 1.5, 0.1, 40, 14.0);
        c.parameters = Fp32();
        c.parameters.radius = 1.0f;
        c.options.depthType = DepthType::ViewDepths;
        add("OrthographicViewDepths", {c});
    }
    {
        // A radius that far pixels cannot reach: the coverage counts both kinds.
        CaseRun c = Named("radius-partly-out-of-reach", Convention::GL);
        c.parameters.radius = 0.3f;
        c.parameters.blur.enable = false;
        add("RadiusPartlyOutOfReach", {c});
    }
    {
        // A radius whose inverse square is 0 in FP32: every falloff is 1 at any finite distance,
        // so only the sky handling keeps sky samples out. The compute CoarseAO holds a sky depth
        // at 1e30 rather than testing it: held at 6e4 instead, this case fails (the others pass,
        // their falloff reaching 0 well before). Its falloff of a sky sample, infinity x 0 here
        // without the shader's floor under invRadius2, is NaN, which lavapipe's and llvmpipe's
        // clamp happen to turn to 0: that floor is for drivers whose clamp of NaN (undefined in
        // GLSL) does otherwise, and this case does not see it.
        CaseRun c = Named("radius-beyond-float-square", Convention::GL);
        c.parameters.radius = 1.0e30f;
        add("RadiusWhoseInverseSquareFlushesToZero", {c});
    }
    {
        CaseRun c = Named("fp16-rgba8", Convention::InfiniteFar);
        c.parameters = Parameters{};
        c.parameters.radius = 2.5f;
        c.outputFormat = OutputFormat::RGBA8;
        add("DefaultFp16StorageAndRgba8Output", {c});
    }
    {
        std::vector<CaseRun> runs;
        for (bool given : {false, true}) {
            CaseRun c = Named(given ? "debug-normals-given" : "debug-normals", Convention::D3D);
            c.parameters = Parameters{};
            c.options.inputNormals = given;
            c.options.output.renderMask =
                given ? RenderMask::DebugNormalY : RenderMask::DebugNormals;
            runs.push_back(c);
        }
        add("DebugNormalViews", runs);
    }
    // Custom blend states go through the graphics composite (on every path): the default
    // (dst * AO), a write mask, and constant / reverse-subtract / max on a multisampled output
    // without blur, over a viewport.
    const auto customBlends = [](CaseRun c, OutputFormat msaaFormat) {
        std::vector<CaseRun> runs;
        c.name = "custom-multiply";
        c.options.output.blendMode = BlendMode::Custom;
        runs.push_back(c);
        c.name = "custom-red-only";
        c.options.output.customBlend.blendEnable = false;
        c.options.output.customBlend.writeMask = 0x1;
        runs.push_back(c);
        c.name = "custom-constant-msaa-noblur";
        c.options.output.customBlend = CustomBlendState{true,
                                                        BlendFactor::ConstantColor,
                                                        BlendFactor::One,
                                                        BlendOp::ReverseSubtract,
                                                        BlendFactor::Zero,
                                                        BlendFactor::One,
                                                        BlendOp::Max,
                                                        0xF,
                                                        {0.5f, 0.25f, 1.0f, 0.0f}};
        c.parameters.blur.enable = false;
        c.outputSamples = 4;
        c.outputFormat = msaaFormat;
        c.options.viewport = Viewport{true, 5, 3, 80, 56, 0.0f, 1.0f};
        runs.push_back(c);
        return runs;
    };
    add("CustomBlendComposite", customBlends(Named("", Convention::D3D), OutputFormat::RGBA32F));
    {
        CaseRun c = Named("msaa-in4-out4", Convention::D3D);
        c.inputSamples = 4;
        c.outputSamples = 4;
        c.options.output.blendMode = BlendMode::MultiplyRGB;
        CaseRun d = c;
        d.name = "msaa-debug-normals-out4";
        d.inputSamples = 1;
        d.options.output.renderMask = RenderMask::DebugNormalX;
        add("MultisampledInputAndOutputMultiply", {c, d});
    }
    // Only the viewport is processed and written; the rest of the output keeps its clear colour
    // (the reference leaves it too, and the whole image is compared).
    {
        CaseRun c = Named("viewport", Convention::D3D);
        c.camera = Courtyard(Convention::D3D, 75.0 / 50.0);
        c.options.viewport = Viewport{true, 13, 7, 75, 50, 0.0f, 1.0f};
        add("ViewportSubRectangle", {c});
    }
    // Tiles of sky, beyond the depth threshold and with a sub-pixel radius are skipped by
    // CoarseAO and the blur; the result must be the reference's all the same.
    {
        CaseRun c = Named("tile-skipping", Convention::D3D);
        c.width = 320;
        c.height = 192;
        c.camera =
            scenes::LookAt(Convention::D3D, {0, 1.5, -6}, {0, 4, 4}, 60, 320.0 / 192, 0.1, 100);
        c.parameters.depthThreshold = DepthThreshold{true, 9.0f, 4.0f};
        CaseRun d = c;
        d.name = "tile-skipping-radius";
        d.parameters = Fp32();
        d.parameters.radius = 0.05f;  // under a pixel beyond a few metres
        add("TileSkippingChangesNothing", {c, d});
    }
    {
        std::vector<CaseRun> runs;
        for (auto [w, h] : {std::pair{1u, 1u}, {3u, 7u}, {641u, 359u}}) {
            CaseRun c = Named("", Convention::D3D);
            c.name = "odd-" + std::to_string(w) + "x" + std::to_string(h);
            c.width = w;
            c.height = h;
            c.camera = Courtyard(Convention::D3D, double(w) / h);
            runs.push_back(c);
        }
        add("OddSizes", runs);
    }

    // The Courtyard in the GL convention at 96x64, one feature at a time.
    const auto base = [](const char* name) {
        CaseRun c = Named(name, Convention::GL);
        c.camera = Courtyard(Convention::GL, 96.0 / 64.0);
        return c;
    };
    add("DefaultParametersGLConvention", {base("default-fp32")});
    {
        CaseRun c = base("no-blur");
        c.parameters.blur.enable = false;
        add("NoBlur", {c});
    }
    {
        CaseRun c = base("steps8-border");
        c.parameters.stepCount = StepCount::Eight;
        c.parameters.depthClampMode = DepthClampMode::ClampToBorder;
        add("StepCountEightAndClampToBorder", {c});
    }
    {
        CaseRun c = base("fp16");
        c.parameters.depthStorage = DepthStorage::FP16;
        add("Fp16Storage", {c});
    }
    {
        // Without the blur, which would hide a part of a depth rounding error.
        CaseRun c = base("fp16-no-blur");
        c.parameters.depthStorage = DepthStorage::FP16;
        c.parameters.blur.enable = false;
        add("Fp16StorageNoBlur", {c});
    }
    {
        CaseRun c = base("dual-layer");
        c.parameters.enableDualLayerAO = true;
        c.options.provideSecondLayer = true;
        add("DualLayerCourtyard", {c});
    }
    {
        CaseRun c = base("input-normals");
        c.options.inputNormals = true;
        add("InputNormals", {c});
    }
    {
        CaseRun c = base("view-depths");
        c.options.depthType = DepthType::ViewDepths;
        add("ViewDepthsInput", {c});
    }
    {
        CaseRun c = base("fg-bg-threshold");
        c.parameters.foregroundAO.enable = true;
        c.parameters.foregroundAO.foregroundViewDepth = 4.0f;
        c.parameters.backgroundAO.enable = true;
        c.parameters.backgroundAO.backgroundViewDepth = 12.0f;
        c.parameters.depthThreshold.enable = true;
        c.parameters.depthThreshold.maxViewDepth = 20.0f;
        c.parameters.depthThreshold.sharpness = 50.0f;
        add("ForegroundBackgroundAndDepthThreshold", {c});
    }
    {
        CaseRun c = base("viewport-multiply");
        c.options.viewport = Viewport{true, 9, 5, 70, 51, 0.0f, 1.0f};
        c.options.output.blendMode = BlendMode::MultiplyRGB;
        c.outputFormat = OutputFormat::RGBA16F;
        add("ViewportSubRectangleAndMultiplyBlend", {c});
    }
    {
        CaseRun c = base("rgba8-power");
        c.parameters.powerExponent = 2.0f;
        c.outputFormat = OutputFormat::RGBA8;
        add("Rgba8OutputAndPowerExponent", {c});
    }
    {
        CaseRun c = base("debug-normals");
        c.options.output.renderMask = RenderMask::DebugNormals;
        add("DebugNormalsView", {c});
    }
    add("CustomBlendStatesGLConvention", customBlends(base(""), OutputFormat::RGBA16F));
    // Multisampled inputs are read at sample 0: the other samples hold a wrong depth on purpose.
    {
        CaseRun c = base("msaa-in4-out4");
        c.inputSamples = 4;
        c.outputSamples = 4;
        c.outputFormat = OutputFormat::RGBA16F;
        add("MultisampledInputAndOutput", {c});
    }
    {
        CaseRun c = base("msaa-out4");
        c.outputSamples = 4;
        c.outputFormat = OutputFormat::RGBA16F;
        add("MultisampledOutput", {c});
    }
    return cases;
}

const std::vector<Case>& Cases() {
    static const std::vector<Case> cases = MakeCases();
    return cases;
}

std::vector<std::string> CaseNames() {
    std::vector<std::string> names;
    for (const Case& c : Cases())
        names.push_back(c.name);
    return names;
}

const Case& CaseNamed(const std::string& name) {
    for (const Case& c : Cases())
        if (c.name == name) return c;
    throw std::invalid_argument("no case " + name);
}

// The frame of a run, pointing into the reference's rendered scene.
TestFrame FrameOf(const CaseRun& c, const RunOptions& options, const ReferenceRun& ref) {
    const bool view = options.depthType == DepthType::ViewDepths;
    TestFrame f;
    f.depth.type = options.depthType;
    f.depth.projection = scenes::ToProjection(c.camera);
    f.depth.metersToViewSpaceUnits = options.metersToViewSpaceUnits;
    f.depth.viewport = options.viewport;
    const DepthFormat format = view || c.inputSamples > 1 ? DepthFormat::R32F : DepthFormat::D32;
    f.depthImage = {c.width, c.height, c.inputSamples, format,
                    view ? &ref.scene.viewDepth.texels : &ref.scene.hardwareDepth.texels};
    if (options.provideSecondLayer) {
        f.secondDepthImage = {
            c.width, c.height, 1, view ? DepthFormat::R32F : DepthFormat::D32,
            view ? &ref.scene.secondViewDepth.texels : &ref.scene.secondHardwareDepth.texels};
    }
    if (options.inputNormals) {
        f.normals.enable = true;
        f.normals.worldToView = scenes::ToMatrix4(c.camera.view);
        f.normals.decodeScale = 2.0f;
        f.normals.decodeBias = -1.0f;
        f.normalTexels = &ref.scene.worldNormals.texels;
    }
    f.output = options.output;
    f.outputFormat = c.outputFormat;
    f.outputSamples = c.outputSamples;
    f.outputClear = options.outputClear;
    return f;
}

RunOptions OptionsOf(const CaseRun& c) {
    RunOptions options = c.options;
    options.render.width = c.width;
    options.render.height = c.height;
    options.render.sampleCount = c.inputSamples;
    options.outputSampleCount = c.outputSamples;
    return options;
}

// A context on the backend of the test's parameter for each test; the validation or debug
// messages of the whole test must be none.
class BackendTest : public ::testing::Test {
protected:
    virtual std::string BackendName() const = 0;
    void SetUp() override {
        backend_ = &Backend(BackendName());
        HBAO_SET_UP_BACKEND(*backend_);
        backend_->TakeMessages();
        const Result r = backend_->CreateContext({});
        ASSERT_TRUE(r.Ok()) << StatusName(r.status) << ": " << r.detail;
    }
    void TearDown() override {
        backend_->ReleaseFrame();
        backend_->ReleaseContext();
        std::string messages;
        const std::vector<std::string> all = backend_->TakeMessages();
        for (const std::string& m : all)
            messages += m + "\n";
        EXPECT_TRUE(all.empty()) << messages;
    }

    // Runs the case on the GPU and the reference; compares every pass the backend exposes and
    // the output.
    void RunAndCompare(const CaseRun& c) {
        std::printf("  case %s (%ux%u) on %s\n", c.name.c_str(), c.width, c.height,
                    backend_->Describe().c_str());
        const RunOptions options = OptionsOf(c);
        const ReferenceRun ref = RunReference(c.scene, c.camera, c.parameters, options);
        ASSERT_TRUE(ref.result.Ok()) << ref.result.detail;
        const Result result = backend_->Render(FrameOf(c, options, ref), c.parameters);
        ASSERT_TRUE(result.Ok()) << StatusName(result.status) << ": " << result.detail;
        CompareAll(ref, c);

        // The output: every pixel (and sample) of the image against the reference's output.
        const uint32_t samples = c.outputSamples;
        const std::vector<float> gpuOut = backend_->ReadOutput();
        ASSERT_EQ(gpuOut.size(), size_t{c.width} * c.height * samples * 4);
        std::vector<double> gpuValues, cpuValues;
        for (uint32_t y = 0; y < c.height; ++y) {
            for (uint32_t x = 0; x < c.width; ++x) {
                for (uint32_t s = 0; s < samples; ++s) {
                    const Float4& t = ref.output.At(x, y, s);
                    const float* g = &gpuOut[((size_t{y} * c.width + x) * samples + s) * 4];
                    for (int ch = 0; ch < 4; ++ch) {
                        gpuValues.push_back(g[ch]);
                        cpuValues.push_back(ch == 0 ? t.r : ch == 1 ? t.g : ch == 2 ? t.b : t.a);
                    }
                }
            }
        }
        ExpectConforms("output", Compare(gpuValues, cpuValues));
        backend_->ReleaseFrame();
    }

    void CompareAll(const ReferenceRun& ref, const CaseRun& c) {
        BackendUnderTest& b = *backend_;
        const reference::Intermediates& p = ref.passes;
        CompareTiles(p.viewDepth[0]);
        CompareCoverage(p);
        if (const core::InternalTarget* t = b.FindTarget(TargetId::ViewDepth)) {
            for (uint32_t layer = 0; layer < t->layers; ++layer)
                ExpectSameDepths("ViewDepth", b.ReadTarget(TargetId::ViewDepth, layer),
                                 p.viewDepth[layer].texels);
        }
        if (const core::InternalTarget* t = b.FindTarget(TargetId::SliceDepth)) {
            // The first and the last slice; depth layer d is channel d.
            const uint32_t channels = core::ChannelCount(t->format);
            ASSERT_EQ(t->layers, 16u);
            ASSERT_LE(channels, 2u);
            for (uint32_t slice : {0u, 15u}) {
                const std::vector<float> gpu = b.ReadTarget(TargetId::SliceDepth, slice);
                std::vector<double> cpu(gpu.size());
                for (uint32_t y = 0; y < t->height; ++y)
                    for (uint32_t x = 0; x < t->width; ++x)
                        for (uint32_t layer = 0; layer < channels; ++layer)
                            cpu[(size_t{y} * t->width + x) * channels + layer] =
                                p.sliceDepth[layer].At(slice, x, y);
                ExpectSameDepths("SliceDepth", gpu, cpu);
            }
        }
        if (const core::InternalTarget* t = b.FindTarget(TargetId::Normals)) {
            const std::vector<float> gpu = b.ReadTarget(TargetId::Normals, 0);
            double worst = 0.0;
            size_t off = 0, count = 0;
            for (uint32_t i = 0; i < t->width * t->height; ++i) {
                if (reference::IsSky(p.viewDepth[0].texels[i])) continue;
                double diff = 0.0;
                for (int ch = 0; ch < 3; ++ch)
                    diff =
                        std::max(diff, double(std::abs(gpu[4 * i + ch] - p.normals.texels[i][ch])));
                worst = std::max(worst, diff);
                if (diff > 2e-3 && off < 4 && std::getenv("HBAO_TEST_VERBOSE")) {
                    std::printf("      (%u,%u) z %.4f gpu (%.4f %.4f %.4f) cpu (%.4f %.4f %.4f)\n",
                                i % t->width, i / t->width, p.viewDepth[0].texels[i], gpu[4 * i],
                                gpu[4 * i + 1], gpu[4 * i + 2], p.normals.texels[i].x,
                                p.normals.texels[i].y, p.normals.texels[i].z);
                }
                off += diff > 2e-3;
                ++count;
            }
            std::printf("    %-12s max |diff| %.2e, %zu of %zu beyond 2e-3\n", "Normals", worst,
                        off, count);
            // RGBA16F storage keeps 2e-3. At a depth edge whose two one-sided differences are
            // almost equally short, float and double may pick different sides (0.10 % of the
            // pixels at 641x359, measured); the AO passes' tolerance is what counts, and this
            // bounds how often the choice differs: 0.2 %.
            EXPECT_LE(off, count / 500);
        }
        if (const core::InternalTarget* t = b.FindTarget(TargetId::SliceAO)) {
            std::vector<double> gpuAll, cpuAll;
            for (uint32_t slice = 0; slice < 16; ++slice) {
                const std::vector<float> gpu = b.ReadTarget(TargetId::SliceAO, slice);
                for (uint32_t y = 0; y < t->height; ++y) {
                    for (uint32_t x = 0; x < t->width; ++x) {
                        const uint32_t fx = 4 * x + slice % 4, fy = 4 * y + slice / 4;
                        if (fx >= c.width || fy >= c.height) continue;
                        gpuAll.push_back(gpu[size_t{y} * t->width + x]);
                        cpuAll.push_back(p.sliceAO.At(slice, x, y));
                    }
                }
            }
            ExpectConforms("CoarseAO", Compare(gpuAll, cpuAll));
        }
        if (b.FindTarget(TargetId::AO) != nullptr) {
            const std::vector<float> gpu = b.ReadTarget(TargetId::AO, 0);
            ExpectConforms("Reinterleave", Compare({gpu.begin(), gpu.end()}, p.ao.texels));
        }
        if (b.FindTarget(TargetId::BlurredX) != nullptr) {
            const std::vector<float> gpu = b.ReadTarget(TargetId::BlurredX, 0);
            ExpectConforms("BlurX", Compare({gpu.begin(), gpu.end()}, p.blurX.texels));
        }
    }

    // The tile ranges LinearizeDepth records: nearest and farthest non-sky view depth of every
    // 32x32 tile, or the reset values for a tile of sky.
    void CompareTiles(const reference::Image<double>& depth) {
        std::vector<uint32_t> keys;
        uint32_t tileCount = 0;
        if (!backend_->ReadTiles(&keys, &tileCount)) return;
        const uint32_t tilesX = (depth.width + 31) / 32, tilesY = (depth.height + 31) / 32;
        ASSERT_EQ(tileCount, tilesX * tilesY);
        const auto decode = [](uint32_t key) {
            const uint32_t bits = (key & 0x80000000u) ? key & 0x7fffffffu : ~key;
            float f;
            std::memcpy(&f, &bits, 4);
            return double(f);
        };
        size_t skyTiles = 0, wrong = 0;
        for (uint32_t ty = 0; ty < tilesY; ++ty) {
            for (uint32_t tx = 0; tx < tilesX; ++tx) {
                double nearest = INFINITY, farthest = -INFINITY;
                for (uint32_t y = ty * 32; y < std::min(depth.height, ty * 32 + 32); ++y)
                    for (uint32_t x = tx * 32; x < std::min(depth.width, tx * 32 + 32); ++x)
                        if (!reference::IsSky(depth.At(x, y))) {
                            nearest = std::min(nearest, depth.At(x, y));
                            farthest = std::max(farthest, depth.At(x, y));
                        }
                const uint32_t tile = ty * tilesX + tx;
                if (std::isinf(nearest)) {
                    ++skyTiles;
                    wrong += keys[tile] != 0xffffffffu || keys[tileCount + tile] != 0u;
                } else {
                    wrong += std::abs(decode(keys[tile]) - nearest) > 2e-4 * std::abs(nearest);
                    wrong += std::abs(decode(keys[tileCount + tile]) - farthest) >
                             2e-4 * std::abs(farthest);
                }
            }
        }
        std::printf("    %-12s %u tiles, %zu all sky, %zu wrong\n", "Tiles", tileCount, skyTiles,
                    wrong);
        EXPECT_EQ(wrong, 0u);
    }

    // The coverage LinearizeDepth counted for the call (Render waited for it, so it is ready),
    // against the reference's count over the same slice depths: the covered pixels exactly (sky
    // is decided on the same stored depths, as the tile ranges are), those out of reach within
    // 0.2 % of the covered pixels plus 2, where FP32 and double may fall on either side of the
    // rule's margin. A backend counts where it keeps tile ranges.
    void CompareCoverage(const reference::Intermediates& p) {
        ContextBase& context = Context();
        const uint64_t call = context.GetStatistics().renderCalls - 1;
        CoverageReport report;
        const Result r = context.GetCallCoverage(call, &report);
        ASSERT_TRUE(r.Ok()) << r.detail;
        std::vector<uint32_t> keys;
        uint32_t tileCount = 0;
        const bool counts = backend_->ReadTiles(&keys, &tileCount) && tileCount > 0;
        ASSERT_EQ(report.valid, counts);
        if (!counts) return;
        const reference::CoverageCounts cpu = reference::CountCoverage(p.setup, p.sliceDepth[0]);
        std::printf("    %-12s %llu pixels, %llu covered, %llu out of reach (reference %llu)\n",
                    "Coverage", static_cast<unsigned long long>(report.pixels),
                    static_cast<unsigned long long>(report.coveredPixels),
                    static_cast<unsigned long long>(report.outOfReachPixels),
                    static_cast<unsigned long long>(cpu.outOfReach));
        EXPECT_EQ(report.call, call);
        EXPECT_EQ(report.pixels, cpu.pixels);
        EXPECT_EQ(report.coveredPixels, cpu.covered);
        const double off = std::abs(double(report.outOfReachPixels) - double(cpu.outOfReach));
        EXPECT_LE(off, 2.0 + 0.002 * double(cpu.covered));
        // The newest ready call is this one.
        CoverageReport newest;
        ASSERT_TRUE(context.GetCoverage(&newest).Ok());
        EXPECT_TRUE(newest.valid && newest.call == call);
    }

    ContextBase& Context() { return *backend_->Context(); }

    BackendUnderTest* backend_ = nullptr;
};

using BackendAndCase = std::tuple<std::string, std::string>;

class Conformance : public BackendTest, public ::testing::WithParamInterface<BackendAndCase> {
protected:
    std::string BackendName() const override { return std::get<0>(GetParam()); }
    const Case& TheCase() const { return CaseNamed(std::get<1>(GetParam())); }
};

TEST_P(Conformance, MatchesTheReference) {
    for (const CaseRun& run : TheCase().runs) {
        RunAndCompare(run);
        if (HasFatalFailure()) return;
    }
}

// PreCreateTargets with a run's parameters and views (viewport size, output description and
// sample count, whether normals are given) creates every size-dependent target that run's
// RenderAO uses: the RenderAO after it creates no image and allocates no memory. (Programs and
// pipelines may still be made by the first RenderAO.) A fresh context for each run, so that
// nothing is left from the one before.
TEST_P(Conformance, PreCreateTargetsLeavesRenderAONothingToCreate) {
    for (const CaseRun& c : TheCase().runs) {
        SCOPED_TRACE(c.name);
        const Result created = backend_->CreateContext({});
        ASSERT_TRUE(created.Ok()) << created.detail;
        const RunOptions options = OptionsOf(c);
        const ReferenceRun ref = RunReference(c.scene, c.camera, c.parameters, options);
        const Viewport& v = options.viewport;
        const uint32_t w = v.enable ? v.width : c.width, h = v.enable ? v.height : c.height;
        const ContextStatistics fresh = Context().GetStatistics();
        PreCreateDesc views;
        views.viewportWidth = w;
        views.viewportHeight = h;
        views.output = options.output;
        views.outputSampleCount = c.outputSamples;
        views.inputNormals = options.inputNormals;
        const Result pre = Context().PreCreateTargets(c.parameters, views);
        ASSERT_TRUE(pre.Ok()) << StatusName(pre.status) << ": " << pre.detail;
        const ContextStatistics before = Context().GetStatistics();
        // A debug view of given normals reads no depth and needs no internal target at all.
        const bool needsTargets =
            options.output.renderMask == RenderMask::AmbientOcclusion || !options.inputNormals;
        if (needsTargets) {
            EXPECT_GT(before.imagesCreated, fresh.imagesCreated)
                << "PreCreateTargets created nothing";
        }
        const Result r = backend_->Render(FrameOf(c, options, ref), c.parameters);
        ASSERT_TRUE(r.Ok()) << StatusName(r.status) << ": " << r.detail;
        const ContextStatistics after = Context().GetStatistics();
        EXPECT_EQ(after.imagesCreated, before.imagesCreated)
            << c.name << ": RenderAO created images PreCreateTargets did not";
        EXPECT_EQ(after.memoryAllocations, before.memoryAllocations)
            << c.name << ": RenderAO allocated memory PreCreateTargets did not";
        backend_->ReleaseFrame();
    }
}

std::string ParamName(const ::testing::TestParamInfo<BackendAndCase>& info) {
    return std::get<0>(info.param) + "_" + std::get<1>(info.param);
}

INSTANTIATE_TEST_SUITE_P(Backends, Conformance,
                         ::testing::Combine(::testing::ValuesIn(BackendNames()),
                                            ::testing::ValuesIn(CaseNames())),
                         ParamName);

// The fused blur runs on the compute paths only (a fragment shader has no shared memory).
class FusedBlur : public Conformance {};

// The fused blur (BlurPasses::Fused: both axes in one pass over a shared tile, the x-blurred
// values kept in FP32) against the reference, under the same tolerances, on the backends whose
// compute path runs it. Auto takes it on GPUs only, so on a CPU device this is where it is tested;
// the timings show that the fused pass is what ran.
bool BlursAO(const CaseRun& run) {
    return run.parameters.blur.enable &&
           run.options.output.renderMask == RenderMask::AmbientOcclusion;
}

std::vector<std::string> CasesThatBlur() {
    std::vector<std::string> names;
    for (const std::string& name : CaseNames()) {
        const std::vector<CaseRun>& runs = CaseNamed(name).runs;
        if (std::any_of(runs.begin(), runs.end(), BlursAO)) names.push_back(name);
    }
    return names;
}

TEST_P(FusedBlur, MatchesTheReference) {
    backend_->ReleaseContext();
    const Result created = backend_->CreateContext({true, BlurPasses::Fused});
    ASSERT_TRUE(created.Ok()) << created.detail;
    for (const CaseRun& run : TheCase().runs) {
        if (!BlursAO(run)) continue;
        RunAndCompare(run);
        if (HasFatalFailure()) return;
        backend_->WaitIdle();
        PassTimings timings;
        ASSERT_TRUE(backend_->GetTimings(&timings).Ok());
        ASSERT_TRUE(timings.valid);
        bool fused = false;
        for (uint32_t i = 0; i < timings.count; ++i)
            fused = fused || std::strcmp(timings.passes[i].pass, "BlurXY") == 0;
        EXPECT_TRUE(fused) << run.name << ": no BlurXY pass ran";
    }
}

INSTANTIATE_TEST_SUITE_P(Backends, FusedBlur,
                         ::testing::Combine(::testing::Values("Vulkan", "GLCompute"),
                                            ::testing::ValuesIn(CasesThatBlur())),
                         ParamName);

class OnBackend : public BackendTest, public ::testing::WithParamInterface<std::string> {
protected:
    std::string BackendName() const override { return GetParam(); }
};

// Steady state: the same frame again creates nothing; a resize creates the new size's targets
// once, and going back reuses the first size's.
TEST_P(OnBackend, ResizeSequenceAndSteadyState) {
    CaseRun c = Named("resize-96x64", Convention::D3D);
    RunAndCompare(c);
    const ContextStatistics first = Context().GetStatistics();
    RunAndCompare(c);
    const ContextStatistics again = Context().GetStatistics();
    EXPECT_EQ(again.pipelinesCreated, first.pipelinesCreated);
    EXPECT_EQ(again.imagesCreated, first.imagesCreated);
    EXPECT_EQ(again.memoryAllocations, first.memoryAllocations);
    EXPECT_EQ(again.renderCalls, first.renderCalls + 1);
    c.name = "resize-64x40";
    c.width = 64;
    c.height = 40;
    c.camera = Courtyard(Convention::D3D, 1.6);
    RunAndCompare(c);
    const ContextStatistics resized = Context().GetStatistics();
    EXPECT_GT(resized.imagesCreated, again.imagesCreated);
    EXPECT_EQ(resized.pipelinesCreated, again.pipelinesCreated) << "pipelines are size-independent";
    c.name = "resize-back-96x64";
    c.width = 96;
    c.height = 64;
    c.camera = Courtyard(Convention::D3D, 1.5);
    RunAndCompare(c);
    EXPECT_EQ(Context().GetStatistics().imagesCreated, resized.imagesCreated);
    EXPECT_GT(Context().GetAllocatedGpuMemoryBytes(), 0u);
}

// Sizes past the device's largest image are refused before anything is created, naming the
// target, its size and the device's limit; the context then works on.
TEST_P(OnBackend, TargetsLargerThanTheDeviceAllowsAreRefused) {
    const ContextStatistics before = Context().GetStatistics();
    for (const uint32_t side : {20000u, 65536u, 0xFFFFFFFFu}) {
        const Result r = Context().PreCreateTargets(Parameters{}, side, side);
        EXPECT_EQ(r.status, Status::InvalidViewportDimensions) << side << ": " << r.detail;
        const std::string size = std::to_string(side) + "x" + std::to_string(side);
        EXPECT_NE(std::string(r.detail).find("ViewDepth target is " + size), std::string::npos)
            << r.detail;
        const bool namesLimit =
            std::string(r.detail).find("maxImageDimension2D") != std::string::npos ||
            std::string(r.detail).find("GL_MAX_TEXTURE_SIZE") != std::string::npos ||
            std::string(r.detail).find("D3D12_REQ_TEXTURE2D_U_OR_V_DIMENSION") !=
                std::string::npos ||
            std::string(r.detail).find("D3D11_REQ_TEXTURE2D_U_OR_V_DIMENSION") != std::string::npos;
        EXPECT_TRUE(namesLimit) << r.detail;
    }
    EXPECT_EQ(Context().GetStatistics().imagesCreated, before.imagesCreated)
        << "nothing was created";
    EXPECT_EQ(Context().GetStatistics().memoryAllocations, before.memoryAllocations);
    const Result r = Context().PreCreateTargets(Parameters{}, 64, 40);
    EXPECT_TRUE(r.Ok()) << StatusName(r.status) << ": " << r.detail;
}

// The blur sharpness profile's foreground scale at its bound keeps every blur weight finite: the
// AO is finite, within [0, 1] and not all 0 (past the bound the sharpness rounds to float
// infinity and a tap at the centre's depth weighs inf * 0); the value past it is refused.
TEST_P(OnBackend, BlurForegroundScaleAtItsBoundKeepsTheAOFinite) {
    const auto camera = scenes::LookAt(Convention::D3D, {-2, 3, -6}, {0, 1, 4}, 60, 1.5, 0.1, 100);
    const auto scene = scenes::Render(scenes::Courtyard(), camera, {48, 32, 1, 0.0f, 1.0f});
    TestFrame frame;
    frame.depth.projection = scenes::ToProjection(camera);
    frame.depthImage = {48, 32, 1, DepthFormat::D32, &scene.hardwareDepth.texels};
    frame.outputFormat = OutputFormat::RGBA32F;
    Parameters p;
    p.blur.sharpnessProfile = {true, static_cast<float>(kMaxBlurSharpnessForegroundScale), 0.0f,
                               20.0f};
    const Result r = backend_->Render(frame, p);
    ASSERT_TRUE(r.Ok()) << StatusName(r.status) << ": " << r.detail;
    const std::vector<float> out = backend_->ReadOutput();
    ASSERT_EQ(out.size(), 48u * 32u * 4u);
    float largest = 0.0f;
    for (size_t i = 0; i < out.size(); i += 4) {
        ASSERT_TRUE(std::isfinite(out[i]) && out[i] >= 0.0f && out[i] <= 1.0f)
            << "pixel " << i / 4 << " = " << out[i];
        largest = std::max(largest, out[i]);
    }
    EXPECT_GT(largest, 0.5f) << "the AO image is all dark";
    p.blur.sharpnessProfile.foregroundSharpnessScale = 1e38f;
    const Result refused = backend_->Render(frame, p);
    EXPECT_EQ(refused.status, Status::ParameterOutOfRange) << refused.detail;
    EXPECT_NE(std::string(refused.detail).find("foregroundSharpnessScale"), std::string::npos)
        << refused.detail;
    backend_->ReleaseFrame();
}

// Views of several sizes in one frame (split screen, a mirror, an editor's viewports) alternate
// every call: up to TargetCache::kMaxSets sizes, each size's targets are made in the first round
// and every later round creates and allocates nothing.
TEST_P(OnBackend, AlternatingViewSizesCreateTargetsOnlyInTheFirstRound) {
    for (const uint32_t sizes : {5u, 8u}) {
        const Result created = backend_->CreateContext({});
        ASSERT_TRUE(created.Ok()) << created.detail;
        std::vector<scenes::RenderedScene> rendered;
        std::vector<TestFrame> frames(sizes);
        for (uint32_t i = 0; i < sizes; ++i) {
            const uint32_t w = 32 + 4 * i, h = 20 + 2 * i;
            const auto camera = scenes::LookAt(Convention::D3D, {-2, 3, -6}, {0, 1, 4}, 60,
                                               double(w) / h, 0.1, 100);
            rendered.push_back(scenes::Render(scenes::Courtyard(), camera, {w, h, 1, 0.0f, 1.0f}));
            frames[i].depth.projection = scenes::ToProjection(camera);
            frames[i].outputFormat = OutputFormat::RGBA16F;
        }
        for (uint32_t i = 0; i < sizes; ++i) {
            frames[i].depthImage = {32 + 4 * i, 20 + 2 * i, 1, DepthFormat::D32,
                                    &rendered[i].hardwareDepth.texels};
        }
        ContextStatistics firstRound;
        const uint32_t rounds = 320 / sizes;
        for (uint32_t round = 0; round < rounds; ++round) {
            for (uint32_t i = 0; i < sizes; ++i) {
                const Result r = backend_->Render(frames[i], Parameters{});
                ASSERT_TRUE(r.Ok()) << StatusName(r.status) << ": " << r.detail;
            }
            if (round == 0) firstRound = Context().GetStatistics();
        }
        const ContextStatistics last = Context().GetStatistics();
        EXPECT_GE(firstRound.imagesCreated, sizes) << sizes << " sizes: one set each";
        EXPECT_EQ(last.imagesCreated, firstRound.imagesCreated)
            << sizes << " sizes alternating for " << rounds << " rounds";
        EXPECT_EQ(last.memoryAllocations, firstRound.memoryAllocations)
            << sizes << " sizes alternating for " << rounds << " rounds";
        EXPECT_EQ(last.renderCalls, uint64_t{rounds} * sizes);
        backend_->ReleaseFrame();
    }
}

// Timestamps on request: one entry per pass of the plan, read back after the GPU finished.
TEST_P(OnBackend, EveryPassIsTimed) {
    // Two blur passes on every device (Auto fuses them on GPUs).
    const Result created = backend_->CreateContext({true, BlurPasses::Two});
    ASSERT_TRUE(created.Ok()) << created.detail;
    PassTimings timings;
    ASSERT_TRUE(backend_->GetTimings(&timings).Ok());
    EXPECT_FALSE(timings.valid) << "nothing rendered yet";

    const auto camera = scenes::LookAt(Convention::D3D, {-2, 3, -6}, {0, 1, 4}, 60, 1.5, 0.1, 100);
    const auto scene = scenes::Render(scenes::Courtyard(), camera, {48, 32, 1, 0.0f, 1.0f});
    TestFrame frame;
    frame.depth.projection = scenes::ToProjection(camera);
    frame.depthImage = {48, 32, 1, DepthFormat::D32, &scene.hardwareDepth.texels};
    frame.outputFormat = OutputFormat::RGBA16F;
    frame.outputClear = {1, 1, 1, 1};
    for (int call = 0; call < 2; ++call) {
        const Result r = backend_->Render(frame, Parameters{});
        ASSERT_TRUE(r.Ok()) << r.detail;
    }
    backend_->WaitIdle();
    ASSERT_TRUE(backend_->GetTimings(&timings).Ok());
    ASSERT_TRUE(timings.valid);
    EXPECT_EQ(timings.call, 1u) << "the newest finished call";
    // A backend that cannot store to this output with compute draws it through its composite.
    const bool composite = !backend_->ComputeWritesOutput(frame.outputFormat);
    const uint32_t passes = composite ? 5u : 4u;
    EXPECT_EQ(timings.count, passes)
        << "LinearizeDepth, CoarseAO (+ normals), BlurX, BlurY" << (composite ? ", Composite" : "");
    EXPECT_STREQ(timings.passes[1].pass, "CoarseAO");
    if (composite && timings.count == passes) {
        EXPECT_STREQ(timings.passes[4].pass, "Composite");
    }
    double sum = 0.0;
    for (uint32_t i = 0; i < timings.count; ++i) {
        std::printf("    %-14s %.3f ms\n", timings.passes[i].pass, timings.passes[i].milliseconds);
        EXPECT_GE(timings.passes[i].milliseconds, 0.0);
        sum += timings.passes[i].milliseconds;
    }
    EXPECT_DOUBLE_EQ(sum, timings.totalMilliseconds);
    EXPECT_GT(timings.totalMilliseconds, 0.0);
    PassTimings first;
    ASSERT_TRUE(backend_->GetCallTimings(0, &first).Ok());
    EXPECT_TRUE(first.valid) << "the first call's timings are kept while its slot is not reused";
    EXPECT_EQ(first.count, passes);
    EXPECT_GT(Context().GetAllocatedGpuMemoryBytes(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Backends, OnBackend, ::testing::ValuesIn(BackendNames()),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                             return param.param;
                         });

#ifdef HBAO_DXBC_TABLE
// The D3D shaders are built ahead of time for a list of switch combinations (D3D has no
// specialisation constants; Shaders/D3D/PrebuiltSwitches.txt): every compute pass of every case
// here, planned as a D3D backend plans it (no multisampled UAVs, so a multisampled output goes
// through the composite; with either blur), must find its DXBC, so that the suite can run on D3D.
TEST(D3DShaders, EveryComputePassOfEveryCaseIsPrebuilt) {
    uint32_t checked = 0;
    for (const Case& testCase : Cases()) {
        for (const CaseRun& c : testCase.runs) {
            for (bool fused : {false, true}) {
                const RunOptions options = OptionsOf(c);
                core::FrameDesc frame;
                frame.depth.type = options.depthType;
                frame.depth.projection = scenes::ToProjection(c.camera);
                frame.depth.metersToViewSpaceUnits = options.metersToViewSpaceUnits;
                frame.depth.viewport = options.viewport;
                frame.depthTexture = {c.width, c.height, c.inputSamples};
                frame.hasSecondDepth = options.provideSecondLayer;
                frame.secondDepthTexture = {c.width, c.height, 1};
                if (options.inputNormals) {
                    frame.normals.enable = true;
                    frame.normals.worldToView = scenes::ToMatrix4(c.camera.view);
                    frame.normals.decodeScale = 2.0f;
                    frame.normals.decodeBias = -1.0f;
                    frame.normalTexture = {c.width, c.height, 1};
                }
                frame.output = options.output;
                frame.outputTexture = {c.width, c.height, c.outputSamples};
                frame.computeWritesMultisampledOutput = false;
                frame.fusedBlur = fused;
                core::FrameSetup setup;
                const Result prepared = core::PrepareFrame(frame, c.parameters, &setup);
                ASSERT_TRUE(prepared.Ok()) << c.name << ": " << prepared.detail;
                const char* format = c.outputFormat == OutputFormat::RGBA8     ? "rgba8"
                                     : c.outputFormat == OutputFormat::RGBA16F ? "rgba16f"
                                                                               : "rgba32f";
                for (uint32_t i = 0; i < setup.plan.count; ++i) {
                    const core::PlannedPass& pass = setup.plan.passes[i];
                    if (pass.kind == core::PassKind::Composite) continue;  // a graphics pass
                    char variant[core::kVariantNameSize];
                    core::ShaderVariantName(core::ShaderFor(pass.kind), format, c.inputSamples > 1,
                                            false, variant);
                    const core::SwitchValues values =
                        core::PassSwitchValues(setup.plan.features, pass);
                    std::string switches;
                    for (uint32_t s = 0; s < core::kSwitchCount; ++s) {
                        char assignment[32];
                        std::snprintf(assignment, sizeof(assignment), " %u=%d", s,
                                      values.values[s]);
                        switches.append(assignment);
                    }
                    EXPECT_NE(dxbc::FindDxbc(variant, values.values), nullptr)
                        << c.name << (fused ? " (fused blur): " : ": ") << core::PassName(pass.kind)
                        << " needs " << variant << " with switches" << switches;
                    ++checked;
                }
            }
        }
    }
    std::printf("    %u compute passes checked\n", checked);
    EXPECT_GT(checked, 0u);
}
#endif

}  // namespace
}  // namespace hbao::testing

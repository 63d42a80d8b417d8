// Every input and feature of the reference: depth types, MSAA, viewport, conventions, normals,
// debug views, blend modes, sky, dual layer, foreground/background, threshold, clamp modes, sizes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

#include "Reference/Passes.h"
#include "ReferenceHarness.h"

namespace hbao {
namespace {

using reference::Float4;
using reference::Image;
using scenes::Convention;
using testing::DefaultCamera;
using testing::MaxAbsDifference;
using testing::RunOptions;
using testing::RunReference;

RunOptions Small(uint32_t w = 96, uint32_t h = 64) {
    RunOptions o;
    o.render.width = w;
    o.render.height = h;
    return o;
}

scenes::Camera CourtyardCamera(Convention c = Convention::D3D, double aspect = 1.5) {
    return scenes::LookAt(c, {-2, 3, -6}, {0, 1, 4}, 60, aspect, 0.1, 100);
}

// At test sizes a 1 m radius covers only a few pixels at the courtyard's distances, under the 4
// full-resolution pixels the nearest sample lies at; a larger one makes the tests see occlusion.
Parameters Occluding() {
    Parameters p;
    p.radius = 2.5f;
    return p;
}

TEST(ReferenceFeatures, MultisampledInputReadsSampleZeroAndOutputGetsEverySample) {
    Parameters p = Occluding();
    RunOptions single = Small();
    RunOptions msaa = Small();
    msaa.render.sampleCount = 4;  // samples 1..3 hold wrong depths on purpose
    msaa.outputSampleCount = 4;
    msaa.inputNormals = true;
    single.inputNormals = true;
    const auto a = RunReference(scenes::Courtyard(), CourtyardCamera(), p, single);
    const auto b = RunReference(scenes::Courtyard(), CourtyardCamera(), p, msaa);
    ASSERT_TRUE(a.result.Ok() && b.result.Ok()) << b.result.detail;
    EXPECT_EQ(MaxAbsDifference(a.passes.finalAO, b.passes.finalAO), 0.0);
    for (uint32_t y = 0; y < 64; ++y)
        for (uint32_t x = 0; x < 96; ++x)
            for (uint32_t s = 0; s < 4; ++s)
                ASSERT_EQ(b.output.At(x, y, s).r, a.output.At(x, y).r) << x << "," << y << "," << s;
}

// A viewport sub-rectangle is processed as if it were the whole image; the rest of the output is
// left as it was.
TEST(ReferenceFeatures, ViewportSubRectangleEqualsTheWholeImageOfThatSize) {
    Parameters p = Occluding();
    const uint32_t w = 80, h = 53, x0 = 9, y0 = 5;
    const auto camera = CourtyardCamera(Convention::D3D, double(w) / h);
    const auto whole = RunReference(scenes::Courtyard(), camera, p, Small(w, h));
    ASSERT_TRUE(whole.result.Ok());

    // The same depths placed inside a larger texture whose other texels are garbage.
    Image<float> big(96, 64, 1, 0.37f);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x)
            big.At(x0 + x, y0 + y) = whole.scene.hardwareDepth.At(x, y);
    reference::Inputs inputs;
    inputs.depth.projection = scenes::ToProjection(camera);
    inputs.depth.viewport = Viewport{true, x0, y0, w, h, 0.0f, 1.0f};
    inputs.depthTexture = &big;
    const Float4 clear{0.1f, 0.2f, 0.3f, 0.4f};
    Image<Float4> target(96, 64, 1, clear);
    reference::Intermediates passes;
    const Result r =
        reference::Render(inputs, p, reference::Output{OutputDesc{}, &target}, &passes);
    ASSERT_TRUE(r.Ok()) << r.detail;
    EXPECT_EQ(MaxAbsDifference(passes.finalAO, whole.passes.finalAO), 0.0);
    for (uint32_t y = 0; y < 64; ++y) {
        for (uint32_t x = 0; x < 96; ++x) {
            const bool inside = x >= x0 && x < x0 + w && y >= y0 && y < y0 + h;
            const Float4 t = target.At(x, y);
            if (inside) {
                ASSERT_FLOAT_EQ(t.r, static_cast<float>(whole.passes.finalAO.At(x - x0, y - y0)));
                ASSERT_EQ(t.a, clear.a);
            } else {
                ASSERT_TRUE(t.r == clear.r && t.g == clear.g && t.b == clear.b && t.a == clear.a);
            }
        }
    }
}

TEST(ReferenceFeatures, DepthSubRangeAndViewDepthsGiveTheSameAO) {
    Parameters p = Occluding();
    p.depthStorage = DepthStorage::FP32;
    const auto full = RunReference(scenes::Courtyard(), CourtyardCamera(), p, Small());
    RunOptions sub = Small();
    sub.render.depthMin = 0.25f;
    sub.render.depthMax = 0.75f;
    sub.depthType = DepthType::HardwareDepthsSubRange;
    sub.viewport.minDepth = 0.25f;
    sub.viewport.maxDepth = 0.75f;
    const auto ranged = RunReference(scenes::Courtyard(), CourtyardCamera(), p, sub);
    RunOptions view = Small();
    view.depthType = DepthType::ViewDepths;
    const auto linear = RunReference(scenes::Courtyard(), CourtyardCamera(), p, view);
    ASSERT_TRUE(full.result.Ok() && ranged.result.Ok() && linear.result.Ok());
    // Storing depth in half the range costs one bit of float precision.
    EXPECT_LT(MaxAbsDifference(full.passes.finalAO, ranged.passes.finalAO), 1.0 / 255.0);
    EXPECT_LT(MaxAbsDifference(full.passes.finalAO, linear.passes.finalAO), 1.0 / 255.0);
    double worstRelative = 0.0;
    for (size_t i = 0; i < full.passes.viewDepth[0].texels.size(); ++i) {
        const double a = full.passes.viewDepth[0].texels[i],
                     b = linear.passes.viewDepth[0].texels[i];
        ASSERT_EQ(reference::IsSky(a), reference::IsSky(b));
        if (!reference::IsSky(a)) worstRelative = std::max(worstRelative, std::abs(a - b) / b);
    }
    EXPECT_LT(worstRelative, 1e-4) << "hardware depths linearise to the view depths";
}

scenes::Scene Mirrored(scenes::Scene scene) {
    for (auto& p : scene.primitives) {
        if (p.kind == scenes::Primitive::Kind::Box) {
            std::swap(p.a.x, p.b.x);
            p.a.x = -p.a.x;
            p.b.x = -p.b.x;
        } else {
            p.a.x = -p.a.x;
            p.b.x = -p.b.x;  // a plane's normal
        }
    }
    return scene;
}

// The same view in every convention gives the same AO. A right-handed camera sees world +x on its
// left, so it looks at the mirrored courtyard from the mirrored eye; GL stores rows bottom-up, so
// its camera is rolled upside down to store the same rows. Infinite far planes keep the ground
// beyond 100 m that the finite ones call sky, so only pixels well inside 100 m are compared.
TEST(ReferenceFeatures, EveryProjectionConventionGivesTheSameAO) {
    Parameters p = Occluding();
    p.depthStorage = DepthStorage::FP32;
    const auto d3d =
        RunReference(scenes::Courtyard(), CourtyardCamera(Convention::D3D), p, Small());
    ASSERT_TRUE(d3d.result.Ok());
    EXPECT_LT(testing::Mean(d3d.passes.finalAO), 0.97) << "the view must show occlusion";
    for (Convention c : {Convention::GL, Convention::Vulkan, Convention::ReversedZ,
                         Convention::InfiniteFar, Convention::ReversedInfinite}) {
        const bool bottomUp = c == Convention::GL || c == Convention::InfiniteFar;
        const bool mirrored = c == Convention::Vulkan;  // right-handed, rows top-down
        const glm::dvec3 flip = mirrored || bottomUp ? glm::dvec3(-1, 1, 1) : glm::dvec3(1);
        // Rolled upside down, a right-handed camera sees world +x on its right again.
        const glm::dvec3 up = bottomUp ? glm::dvec3(0, -1, 0) : glm::dvec3(0, 1, 0);
        const auto camera = scenes::LookAt(
            c, glm::dvec3(-2, 3, -6) * (mirrored ? flip : glm::dvec3(1)),
            glm::dvec3(0, 1, 4) * (mirrored ? flip : glm::dvec3(1)), 60, 1.5, 0.1, 100, 10.0, up);
        const auto run = RunReference(
            mirrored ? Mirrored(scenes::Courtyard()) : scenes::Courtyard(), camera, p, Small());
        ASSERT_TRUE(run.result.Ok()) << run.result.detail;
        double worst = 0.0;
        for (size_t i = 0; i < run.passes.finalAO.texels.size(); ++i) {
            if (!(d3d.passes.viewDepth[0].texels[i] < 50.0)) continue;
            worst = std::max(worst,
                             std::abs(run.passes.finalAO.texels[i] - d3d.passes.finalAO.texels[i]));
        }
        RecordProperty("max_abs_difference_convention_" + std::to_string(static_cast<int>(c)),
                       std::to_string(worst));
        EXPECT_LT(worst, 1.0 / 255.0) << "convention " << static_cast<int>(c);
    }
}

// Reconstructed and decoded normals agree on planar geometry, and the debug views show them in
// the canonical view space (+x right, +y up, +z forward) whatever the convention.
TEST(ReferenceFeatures, DebugNormalsShowCanonicalViewSpaceNormals) {
    for (Convention c : {Convention::D3D, Convention::GL, Convention::Vulkan}) {
        const auto camera = scenes::LookAt(c, {0, 3, -4}, {0, 0, 2}, 60, 1, 0.1, 100);
        // The floor normal in a camera pitched down: up and towards the camera.
        const glm::dvec3 forward = glm::normalize(glm::dvec3(0, -3, 6));
        const glm::dvec3 right(1, 0, 0);
        const glm::dvec3 up = glm::cross(forward, right);
        const glm::dvec3 expected(0.0, glm::dot(glm::dvec3(0, 1, 0), up),
                                  glm::dot(glm::dvec3(0, 1, 0), forward));
        for (bool inputNormals : {false, true}) {
            RunOptions o = Small(32, 32);
            o.inputNormals = inputNormals;
            o.output.renderMask = RenderMask::DebugNormals;
            const auto run = RunReference(scenes::FlatFloor(), camera, Parameters{}, o);
            ASSERT_TRUE(run.result.Ok()) << run.result.detail;
            EXPECT_TRUE(run.passes.sliceAO.texels.empty()) << "debug views run no AO pass";
            const bool bottomUp = c == Convention::GL;
            const uint32_t row = bottomUp ? 4 : 27;  // a floor row near the bottom of the view
            for (uint32_t x = 2; x < 30; x += 5) {
                const glm::dvec3 n = run.passes.normals.At(x, row);
                EXPECT_NEAR(n.x, expected.x, 1e-4);
                EXPECT_NEAR(n.y, expected.y, 1e-4);
                EXPECT_NEAR(n.z, expected.z, 1e-4);
                const Float4 t = run.output.At(x, row);
                EXPECT_NEAR(t.r, expected.x * 0.5 + 0.5, 1e-4);
                EXPECT_NEAR(t.g, expected.y * 0.5 + 0.5, 1e-4);
                EXPECT_NEAR(t.b, expected.z * 0.5 + 0.5, 1e-4);
                EXPECT_EQ(t.a, o.outputClear.a);
            }
        }
    }
}

TEST(ReferenceFeatures, SingleAxisDebugViewsBroadcastOneComponent) {
    const auto camera = scenes::LookAt(Convention::D3D, {0, 3, -4}, {0, 0, 2}, 60, 1, 0.1, 100);
    const RenderMask masks[] = {RenderMask::DebugNormalX, RenderMask::DebugNormalY,
                                RenderMask::DebugNormalZ};
    for (int axis = 0; axis < 3; ++axis) {
        RunOptions o = Small(16, 16);
        o.output.renderMask = masks[axis];
        const auto run = RunReference(scenes::FlatFloor(), camera, Parameters{}, o);
        ASSERT_TRUE(run.result.Ok());
        const Float4 t = run.output.At(8, 14);
        const double e = run.passes.normals.At(8, 14)[axis] * 0.5 + 0.5;
        EXPECT_NEAR(t.r, e, 1e-6);
        EXPECT_NEAR(t.g, e, 1e-6);
        EXPECT_NEAR(t.b, e, 1e-6);
    }
}

TEST(ReferenceFeatures, BlendModesWriteWhatTheyPromise) {
    Parameters p = Occluding();
    RunOptions o = Small();
    const auto overwrite = RunReference(scenes::Courtyard(), CourtyardCamera(), p, o);
    o.output.blendMode = BlendMode::MultiplyRGB;
    const auto multiply = RunReference(scenes::Courtyard(), CourtyardCamera(), p, o);
    o.output.blendMode = BlendMode::Custom;  // the default custom state is dst * src colour
    const auto custom = RunReference(scenes::Courtyard(), CourtyardCamera(), p, o);
    o.output.customBlend.writeMask = 0x1;  // red only, replace
    o.output.customBlend.blendEnable = false;
    const auto redOnly = RunReference(scenes::Courtyard(), CourtyardCamera(), p, o);
    o.output.customBlend = CustomBlendState{true,
                                            BlendFactor::ConstantColor,
                                            BlendFactor::One,
                                            BlendOp::ReverseSubtract,
                                            BlendFactor::Zero,
                                            BlendFactor::One,
                                            BlendOp::Max,
                                            0xF,
                                            {0.5f, 0.25f, 1.0f, 0.0f}};
    const auto constant = RunReference(scenes::Courtyard(), CourtyardCamera(), p, o);
    for (const auto* run : {&overwrite, &multiply, &custom, &redOnly, &constant})
        ASSERT_TRUE(run->result.Ok());
    const Float4 c = o.outputClear;
    int darkPixels = 0;
    for (uint32_t y = 0; y < 64; ++y) {
        for (uint32_t x = 0; x < 96; ++x) {
            const float ao = static_cast<float>(overwrite.passes.finalAO.At(x, y));
            darkPixels += ao < 0.9f;
            const Float4 a = overwrite.output.At(x, y), m = multiply.output.At(x, y),
                         k = custom.output.At(x, y), r = redOnly.output.At(x, y),
                         q = constant.output.At(x, y);
            ASSERT_FLOAT_EQ(a.r, ao);
            ASSERT_FLOAT_EQ(a.g, ao);
            ASSERT_EQ(a.a, c.a);
            ASSERT_FLOAT_EQ(m.r, c.r * ao);
            ASSERT_FLOAT_EQ(m.b, c.b * ao);
            ASSERT_EQ(m.a, c.a);
            ASSERT_FLOAT_EQ(k.r, m.r);
            ASSERT_FLOAT_EQ(k.g, m.g);
            ASSERT_FLOAT_EQ(k.a, c.a);
            ASSERT_FLOAT_EQ(r.r, ao);
            ASSERT_EQ(r.g, c.g);
            ASSERT_EQ(r.a, c.a);
            ASSERT_NEAR(q.r, c.r - 0.5f * ao, 1e-6);  // dst * 1 - src * constant
            ASSERT_NEAR(q.g, c.g - 0.25f * ao, 1e-6);
            ASSERT_NEAR(q.a, std::max(c.a, ao), 1e-6);
        }
    }
    EXPECT_GT(darkPixels, 50) << "the scene must have occlusion for this test to mean anything";
}

TEST(ReferenceFeatures, SkyIsExactlyOneAndOccludesNothing) {
    Parameters p;
    const auto run = RunReference(scenes::Courtyard(), CourtyardCamera(), p, Small());
    ASSERT_TRUE(run.result.Ok());
    int sky = 0;
    for (uint32_t y = 0; y < 64; ++y) {
        for (uint32_t x = 0; x < 96; ++x) {
            if (run.scene.hit.At(x, y)) continue;
            ++sky;
            ASSERT_EQ(run.passes.finalAO.At(x, y), 1.0);
            ASSERT_TRUE(reference::IsSky(run.passes.viewDepth[0].At(x, y)));
        }
    }
    EXPECT_GT(sky, 100);
}

TEST(ReferenceFeatures, BadDepthValuesAreSky) {
    const auto camera = DefaultCamera(Convention::D3D);
    Image<float> depth(8, 8, 1, 0.5f);
    depth.At(0, 0) = std::nanf("");
    depth.At(1, 0) = std::numeric_limits<float>::infinity();
    depth.At(2, 0) = -std::numeric_limits<float>::infinity();
    depth.At(3, 0) = 1.0f;  // the far plane
    depth.At(4, 0) = 1.5f;  // beyond it
    reference::Inputs inputs;
    inputs.depth.projection = scenes::ToProjection(camera);
    inputs.depthTexture = &depth;
    Image<Float4> target(8, 8);
    reference::Intermediates passes;
    ASSERT_TRUE(reference::Render(inputs, Parameters{}, {OutputDesc{}, &target}, &passes).Ok());
    for (uint32_t x = 0; x < 5; ++x)
        EXPECT_TRUE(reference::IsSky(passes.viewDepth[0].At(x, 0)));
    EXPECT_FALSE(reference::IsSky(passes.viewDepth[0].At(5, 0)));
    for (double v : passes.finalAO.texels)
        EXPECT_TRUE(v >= 0.0 && v <= 1.0);

    // View depths: zero, negative and infinite are sky too.
    Image<float> view(4, 1, 1, 3.0f);
    view.At(0, 0) = 0.0f;
    view.At(1, 0) = -2.0f;
    view.At(2, 0) = std::numeric_limits<float>::infinity();
    inputs.depth.type = DepthType::ViewDepths;
    inputs.depthTexture = &view;
    Image<Float4> small(4, 1);
    ASSERT_TRUE(reference::Render(inputs, Parameters{}, {OutputDesc{}, &small}, &passes).Ok());
    for (uint32_t x = 0; x < 3; ++x)
        EXPECT_TRUE(reference::IsSky(passes.viewDepth[0].At(x, 0)));
    EXPECT_EQ(passes.viewDepth[0].At(3, 0), 3.0);
}

// Dual layer: background pixels next to a foreground figure lose the occlusion of the geometry
// the figure hides (a white halo); the second layer gives it back. Compared before the blur, which
// works on the first layer only and bleeds one pixel across every silhouette.
TEST(ReferenceFeatures, DualLayerRestoresOcclusionHiddenBehindTheForeground) {
    const auto camera =
        scenes::LookAt(Convention::D3D, {0, 0.6, -1}, {0, 0.4, 6}, 60, 1.5, 0.1, 100);
    Parameters p;
    p.radius = 1.5f;
    RunOptions o = Small(96, 64);
    scenes::Scene withoutFigure = scenes::FigureBeforeWall();
    withoutFigure.primitives.pop_back();
    const auto truth = RunReference(withoutFigure, camera, p, o);
    const auto single = RunReference(scenes::FigureBeforeWall(), camera, p, o);
    p.enableDualLayerAO = true;
    o.provideSecondLayer = true;
    const auto dual = RunReference(scenes::FigureBeforeWall(), camera, p, o);
    ASSERT_TRUE(truth.result.Ok() && single.result.Ok() && dual.result.Ok()) << dual.result.detail;
    double singleError = 0.0, dualError = 0.0;
    int count = 0;
    const auto& layer0 = single.scene.viewDepth;
    const auto& layer1 = single.scene.secondViewDepth;
    for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 96; ++x) {
            if (layer0.At(x, y) != layer1.At(x, y)) continue;  // covered by the figure
            // Background farther than the figure (view depth <= 5.3) by more than the radius:
            // the figure casts no occlusion there, so the scene without it is the truth.
            if (!(layer0.At(x, y) > 6.8f)) continue;
            ++count;
            singleError += std::abs(single.passes.ao.At(x, y) - truth.passes.ao.At(x, y));
            dualError += std::abs(dual.passes.ao.At(x, y) - truth.passes.ao.At(x, y));
        }
    }
    ASSERT_GT(count, 200);
    RecordProperty("halo_error_sum_single", std::to_string(singleError));
    RecordProperty("halo_error_sum_dual", std::to_string(dualError));
    EXPECT_GT(singleError, 1.0) << "the single-layer halo must be visible";
    EXPECT_LT(dualError, 0.1 * singleError);
}

// BackgroundAO only widens the kernel beyond BackgroundViewDepth, ForegroundAO only narrows it
// nearer than ForegroundViewDepth: pixels on the other side are bit-for-bit unchanged.
TEST(ReferenceFeatures, ForegroundAndBackgroundAOActOnlyOnTheirSide) {
    Parameters base = Occluding();
    base.blur.enable = false;
    const auto camera = CourtyardCamera();
    const auto off = RunReference(scenes::Courtyard(), camera, base, Small());
    Parameters bg = base;
    bg.backgroundAO = BackgroundAO{true, 8.0f};
    Parameters fg = base;
    fg.foregroundAO = ForegroundAO{true, 8.0f};
    const auto withBg = RunReference(scenes::Courtyard(), camera, bg, Small());
    const auto withFg = RunReference(scenes::Courtyard(), camera, fg, Small());
    ASSERT_TRUE(off.result.Ok() && withBg.result.Ok() && withFg.result.Ok());
    int bgChanged = 0, fgChanged = 0;
    double bgSum = 0.0, fgSum = 0.0;
    for (uint32_t y = 0; y < 64; ++y) {
        for (uint32_t x = 0; x < 96; ++x) {
            const double z = off.passes.viewDepth[0].At(x, y);
            if (reference::IsSky(z)) continue;
            const double a = off.passes.ao.At(x, y);
            if (z <= 8.0) {
                ASSERT_EQ(withBg.passes.ao.At(x, y), a) << x << "," << y;
            } else {
                bgChanged += withBg.passes.ao.At(x, y) != a;
                bgSum += withBg.passes.ao.At(x, y) - a;
            }
            if (z >= 8.0) {
                ASSERT_EQ(withFg.passes.ao.At(x, y), a) << x << "," << y;
            } else {
                fgChanged += withFg.passes.ao.At(x, y) != a;
                fgSum += withFg.passes.ao.At(x, y) - a;
            }
        }
    }
    EXPECT_GT(bgChanged, 20);
    EXPECT_GT(fgChanged, 10);
    EXPECT_LT(bgSum, 0.0) << "a wider kernel in the distance finds more occlusion";
    EXPECT_GT(fgSum, 0.0) << "a narrower kernel up close finds less";
}

TEST(ReferenceFeatures, DepthThresholdFadesAOOutBeyondMaxViewDepth) {
    Parameters p = Occluding();
    p.blur.enable = false;
    p.depthThreshold = DepthThreshold{true, 10.0f, 4.0f};
    Parameters off = p;
    off.depthThreshold.enable = false;
    const auto faded = RunReference(scenes::Courtyard(), CourtyardCamera(), p, Small());
    const auto plain = RunReference(scenes::Courtyard(), CourtyardCamera(), off, Small());
    ASSERT_TRUE(faded.result.Ok() && plain.result.Ok());
    int beyond = 0;
    for (uint32_t y = 0; y < 64; ++y) {
        for (uint32_t x = 0; x < 96; ++x) {
            const double z = plain.passes.sliceDepth[0].At((x % 4) + 4 * (y % 4), x / 4, y / 4);
            if (reference::IsSky(z)) continue;
            if (z >= 10.0) {
                ++beyond;
                ASSERT_EQ(faded.passes.ao.At(x, y), 1.0);
            } else if (z <= 10.0 * (1.0 - 1.0 / 4.0)) {
                ASSERT_EQ(faded.passes.ao.At(x, y), plain.passes.ao.At(x, y));
            }
        }
    }
    EXPECT_GT(beyond, 50);
}

TEST(ReferenceFeatures, RadiusUnderOnePixelTakesNoSamples) {
    Parameters p;
    p.radius = 1e-4f;
    const auto run = RunReference(scenes::Courtyard(), CourtyardCamera(), p, Small());
    ASSERT_TRUE(run.result.Ok());
    for (double v : run.passes.ao.texels)
        ASSERT_EQ(v, 1.0);
}

// The coverage report's rule (reference::OutOfReach, the shaders' hbaoOutOfReach): a pixel it
// calls out of reach gets exactly 1, in every kind of view and radius, and the rule is tight: at
// twice a radius that leaves a pixel out of reach, the pixel often is occluded.
TEST(ReferenceFeatures, PixelsOutOfReachGetExactlyOneAndTheRuleIsTight) {
    struct View {
        const char* name;
        scenes::Camera camera;
        bool backgroundAndForeground;
    };
    const View views[] = {
        {"courtyard 60 degrees", CourtyardCamera(), false},
        {"courtyard 120 degrees",
         scenes::LookAt(Convention::GL, {-2, 3, -6}, {0, 1, 4}, 120, 1.5, 0.1, 100), false},
        {"courtyard orthographic",
         scenes::LookAt(Convention::Orthographic, {-6, 6, -6}, {0, 0, 3}, 0, 1.5, 0.1, 40, 14.0),
         false},
        {"courtyard background and foreground AO", CourtyardCamera(), true},
    };
    uint64_t outOfReach = 0, nearlyOutOfReach = 0, nearlyOutOfReachOccluded = 0;
    for (const View& view : views) {
        for (float radius : {0.02f, 0.05f, 0.1f, 0.2f, 0.4f, 0.8f}) {
            Parameters p;
            p.radius = radius;
            p.blur.enable = false;
            if (view.backgroundAndForeground) {
                p.backgroundAO = BackgroundAO{true, 30.0f};
                p.foregroundAO = ForegroundAO{true, 4.0f};
            }
            const auto run = RunReference(scenes::Courtyard(), view.camera, p, Small());
            ASSERT_TRUE(run.result.Ok()) << run.result.detail;
            const core::FrameSetup& setup = run.passes.setup;
            core::FrameSetup half = setup;
            half.radius *= 0.5;
            half.radiusToScreen *= 0.5;
            for (uint32_t y = 0; y < setup.height; ++y) {
                for (uint32_t x = 0; x < setup.width; ++x) {
                    const double z =
                        run.passes.sliceDepth[0].At((x % 4) + 4 * (y % 4), x / 4, y / 4);
                    if (reference::IsSky(z)) continue;
                    const int xi = static_cast<int>(x), yi = static_cast<int>(y);
                    if (reference::OutOfReach(setup, xi, yi, z)) {
                        ++outOfReach;
                        ASSERT_EQ(run.passes.ao.At(x, y), 1.0)
                            << view.name << ", radius " << radius << ", pixel " << x << "," << y;
                    } else if (reference::OutOfReach(half, xi, yi, z)) {
                        ++nearlyOutOfReach;
                        nearlyOutOfReachOccluded += run.passes.ao.At(x, y) < 1.0;
                    }
                }
            }
            const reference::CoverageCounts counts =
                reference::CountCoverage(setup, run.passes.sliceDepth[0]);
            EXPECT_EQ(counts.pixels, uint64_t{setup.width} * ((setup.height + 15) / 16));
        }
    }
    std::printf("  %llu pixels out of reach; of %llu within a factor 2 of it, %llu occluded\n",
                static_cast<unsigned long long>(outOfReach),
                static_cast<unsigned long long>(nearlyOutOfReach),
                static_cast<unsigned long long>(nearlyOutOfReachOccluded));
    EXPECT_GT(outOfReach, 10000u);
    // Pixels whose radius is between the bound and twice it are occluded now and then (253 of
    // 9460 here, most of them on open floor and walls, which nothing occludes at any radius):
    // were the bound loose by a factor of two or more, none of them could be.
    EXPECT_GT(nearlyOutOfReachOccluded, 100u);
}

// The clamp mode only matters for samples that fall off the image.
TEST(ReferenceFeatures, ClampModesDifferOnlyNearTheEdges) {
    Parameters edge = Occluding();
    edge.blur.enable = false;
    edge.radius = 0.5f;
    Parameters border = edge;
    border.depthClampMode = DepthClampMode::ClampToBorder;
    // Looking down, the ground recedes towards the top edge, where clamped depths put off-screen
    // samples in front of it.
    const auto camera = scenes::LookAt(Convention::D3D, {0, 6, -2}, {0, 0, 3}, 60, 1.5, 0.1, 100);
    const auto a = RunReference(scenes::Courtyard(), camera, edge, Small());
    const auto b = RunReference(scenes::Courtyard(), camera, border, Small());
    ASSERT_TRUE(a.result.Ok() && b.result.Ok());
    int edgeDiffs = 0;
    for (uint32_t y = 0; y < 64; ++y) {
        for (uint32_t x = 0; x < 96; ++x) {
            const double z = a.passes.viewDepth[0].At(x, y);
            if (reference::IsSky(z)) continue;
            const double reach = core::RadiusPixelsAt(a.passes.setup, z) + 8.0;
            const bool interior = x >= reach && y >= reach && x + reach < 96 && y + reach < 64;
            if (interior) {
                ASSERT_EQ(a.passes.ao.At(x, y), b.passes.ao.At(x, y)) << x << "," << y;
            } else {
                edgeDiffs += a.passes.ao.At(x, y) != b.passes.ao.At(x, y);
            }
        }
    }
    EXPECT_GT(edgeDiffs, 0);
}

TEST(ReferenceFeatures, OddAndTinySizesGiveFiniteResultsInRange) {
    for (auto [w, h] : {std::pair{1u, 1u}, {3u, 7u}, {7u, 3u}, {13u, 9u}, {2u, 1u}}) {
        for (bool border : {false, true}) {
            Parameters p;
            p.depthClampMode = border ? DepthClampMode::ClampToBorder : DepthClampMode::ClampToEdge;
            const auto run =
                RunReference(scenes::Courtyard(), CourtyardCamera(Convention::D3D, double(w) / h),
                             p, Small(w, h));
            ASSERT_TRUE(run.result.Ok()) << w << "x" << h;
            ASSERT_EQ(run.passes.finalAO.texels.size(), size_t{w} * h);
            for (double v : run.passes.finalAO.texels)
                ASSERT_TRUE(v >= 0.0 && v <= 1.0) << v;
        }
    }
}

TEST(ReferenceFeatures, RenderRefusesMissingPointers) {
    reference::Intermediates passes;
    Image<Float4> target(4, 4);
    reference::Inputs inputs;
    EXPECT_EQ(reference::Render(inputs, Parameters{}, {OutputDesc{}, &target}, &passes).status,
              Status::NullArgument);
    Image<float> depth(4, 4, 1, 0.5f);
    inputs.depthTexture = &depth;
    inputs.normals.enable = true;
    const Result r = reference::Render(inputs, Parameters{}, {OutputDesc{}, &target}, &passes);
    EXPECT_EQ(r.status, Status::NullArgument);
    EXPECT_NE(std::string(r.detail).find("normalTexture"), std::string::npos);
}

}  // namespace
}  // namespace hbao

// The Vulkan backend against the CPU reference, pass by pass and end to end, on lavapipe (or the
// GPU present) with the Khronos validation layer: any validation message fails the test.
// Tolerance with FP32 depth storage (the issue's): |GPU - reference| <= 1/255 on at least 99.9 %
// of pixels and <= 4/255 everywhere. Each case prints its figures.
#include <gtest/gtest.h>
#include <hbao/Vulkan.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "../Unit/ConformanceChecks.h"
#include "../Unit/ReferenceHarness.h"
#include "RHI/Vulkan/VulkanContext.h"
#include "VulkanTestDevice.h"

namespace hbao::testing {
namespace {

using core::TargetId;
using reference::Float4;
using scenes::Convention;

VulkanTestDevice& Device() {
    static VulkanTestDevice device;
    return device;
}

// A context on the test device; null (with the reason in the test log) when creation fails.
vk::Context* CreateTestContext(bool timestamps = false) {
    vk::ContextCreateInfo info;
    info.instance = Device().instance();
    info.physicalDevice = Device().physicalDevice();
    info.device = Device().device();
    info.queueFamilyIndex = Device().queueFamily();
    info.enableTimestamps = timestamps;
    vk::Context* context = nullptr;
    const Result r = vk::CreateContext(info, &context);
    EXPECT_TRUE(r.Ok()) << StatusName(r.status) << ": " << r.detail;
    return context;
}

struct Case {
    std::string name;
    scenes::Scene scene = scenes::Courtyard();
    scenes::Camera camera;
    uint32_t width = 96, height = 64;
    Parameters parameters;
    RunOptions options;
    VkFormat outputFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
    uint32_t inputSamples = 1;   // > 1: an R32F multisampled depth whose samples 1.. are wrong
    uint32_t outputSamples = 1;  // > 1: a multisampled output, every sample checked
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

class VulkanConformance : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(Device().ok()) << Device().error();
        Device().ClearValidationMessages();
        context_ = CreateTestContext();
        ASSERT_NE(context_, nullptr);
    }
    void TearDown() override {
        if (context_ != nullptr) context_->Release();
        std::string messages;
        for (const std::string& m : Device().validationMessages())
            messages += m + "\n";
        EXPECT_TRUE(Device().validationMessages().empty()) << messages;
    }

    // Runs the case on the GPU and the reference; compares every pass the plan ran.
    void Run(const Case& c) {
        std::printf("  case %s (%ux%u) on %s\n", c.name.c_str(), c.width, c.height,
                    Device().deviceName().c_str());
        RunOptions options = c.options;
        options.render.width = c.width;
        options.render.height = c.height;
        options.render.sampleCount = c.inputSamples;
        options.outputSampleCount = c.outputSamples;
        const ReferenceRun ref = RunReference(c.scene, c.camera, c.parameters, options);
        ASSERT_TRUE(ref.result.Ok()) << ref.result.detail;
        VulkanTestDevice& d = Device();
        const bool view = options.depthType == DepthType::ViewDepths;
        const bool msaaInput = c.inputSamples > 1;
        // Multisampled depth comes as an R32F colour image filled per sample by a test shader
        // (a depth format cannot be written that way); the backend reads either kind.
        const VkFormat depthFormat =
            view || msaaInput ? VK_FORMAT_R32_SFLOAT : VK_FORMAT_D32_SFLOAT;
        const VkImageLayout depthLayout = view || msaaInput
                                              ? VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL
                                              : VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL;
        const auto& depthData = view ? ref.scene.viewDepth : ref.scene.hardwareDepth;
        TestImage depth;
        if (msaaInput) {
            depth = d.CreateImage(depthFormat, c.width, c.height,
                                  VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT,
                                  c.inputSamples);
            d.UploadSamples(depth, depthData.texels, 1, depthLayout);
        } else {
            depth = d.CreateImage(depthFormat, c.width, c.height, VK_IMAGE_USAGE_SAMPLED_BIT);
            d.Upload(depth, depthData.texels.data(), depthData.texels.size() * 4, depthLayout);
        }
        TestImage second, normals;
        vk::InputData input;
        input.depth.type = options.depthType;
        input.depth.projection = scenes::ToProjection(c.camera);
        input.depth.metersToViewSpaceUnits = options.metersToViewSpaceUnits;
        input.depth.viewport = options.viewport;
        input.depthTexture = {
            depth.image, depth.view, depthFormat, depthLayout, {c.width, c.height, c.inputSamples}};
        if (options.provideSecondLayer) {
            const auto& data = view ? ref.scene.secondViewDepth : ref.scene.secondHardwareDepth;
            second = d.CreateImage(depthFormat, c.width, c.height, VK_IMAGE_USAGE_SAMPLED_BIT);
            d.Upload(second, data.texels.data(), data.texels.size() * 4, depthLayout);
            input.secondDepthTexture = {second.image,
                                        second.view,
                                        depthFormat,
                                        depthLayout,
                                        {c.width, c.height, c.inputSamples}};
        }
        if (options.inputNormals) {
            normals = d.CreateImage(VK_FORMAT_R32G32B32A32_SFLOAT, c.width, c.height,
                                    VK_IMAGE_USAGE_SAMPLED_BIT);
            d.Upload(normals, ref.scene.worldNormals.texels.data(),
                     ref.scene.worldNormals.texels.size() * 16,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
            input.normals.enable = true;
            input.normals.worldToView = scenes::ToMatrix4(c.camera.view);
            input.normals.decodeScale = 2.0f;
            input.normals.decodeBias = -1.0f;
            input.normalTexture = {normals.image,
                                   normals.view,
                                   VK_FORMAT_R32G32B32A32_SFLOAT,
                                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                   {c.width, c.height, 1}};
        }
        TestImage out = d.CreateImage(c.outputFormat, c.width, c.height,
                                      VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                          VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                                      c.outputSamples);
        const float clear[4] = {options.outputClear.r, options.outputClear.g, options.outputClear.b,
                                options.outputClear.a};
        d.Clear(out, clear, VK_IMAGE_LAYOUT_GENERAL);
        vk::OutputData output;
        output.desc = options.output;
        output.target = {out.image,
                         out.view,
                         c.outputFormat,
                         VK_IMAGE_LAYOUT_GENERAL,
                         {c.width, c.height, c.outputSamples}};

        Result result;
        d.Submit([&](VkCommandBuffer cb) {
            result = context_->RenderAO(cb, input, c.parameters, output);
        });
        ASSERT_TRUE(result.Ok()) << StatusName(result.status) << ": " << result.detail;
        CompareAll(ref, c);

        // The output: every pixel of the viewport against the reference's output.
        const uint32_t samples = c.outputSamples;
        const std::vector<float> gpuOut = samples > 1
                                              ? d.DownloadSamples(out, VK_IMAGE_LAYOUT_GENERAL)
                                              : d.Download(out.image, c.outputFormat, c.width,
                                                           c.height, 0, VK_IMAGE_LAYOUT_GENERAL);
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
        const Figures figures = Compare(gpuValues, cpuValues);
        if (c.parameters.depthStorage == DepthStorage::FP32) {
            ExpectConforms("output", figures);
        } else {
            ExpectConformsWithFp16Storage("output", figures);
        }
        for (TestImage* image : {&depth, &second, &normals, &out})
            if (image->image != VK_NULL_HANDLE) d.Destroy(*image);
    }

    void CompareAll(const ReferenceRun& ref, const Case& c) {
        // With FP16 storage the passes after the deinterleave are only reported (see Run).
        const auto check = [&c](const char* what, const Figures& f) {
            if (c.parameters.depthStorage == DepthStorage::FP32) {
                ExpectConforms(what, f);
            } else {
                Report(what, f);
            }
        };
        const vk::TargetSet* targets = vk::LastTargetSet(context_);
        ASSERT_NE(targets, nullptr);
        VulkanTestDevice& d = Device();
        const auto download = [&](const vk::TargetImage& t, uint32_t layer) {
            return d.Download(
                t.image,
                [&] {
                    switch (t.desc.format) {
                        case core::TargetFormat::R16F:
                            return VK_FORMAT_R16_SFLOAT;
                        case core::TargetFormat::R32F:
                            return VK_FORMAT_R32_SFLOAT;
                        default:
                            return VK_FORMAT_R16G16B16A16_SFLOAT;
                    }
                }(),
                t.desc.width, t.desc.height, layer, VK_IMAGE_LAYOUT_GENERAL);
        };
        const reference::Intermediates& p = ref.passes;
        if (targets->tiles != VK_NULL_HANDLE) CompareTiles(*targets, p.viewDepth[0]);
        if (const vk::TargetImage* t = targets->Find(TargetId::ViewDepth)) {
            for (uint32_t layer = 0; layer < t->desc.layers; ++layer)
                ExpectSameDepths("ViewDepth", download(*t, layer), p.viewDepth[layer].texels);
        }
        if (const vk::TargetImage* t = targets->Find(TargetId::SliceDepth);
            t && c.parameters.depthStorage == DepthStorage::FP32) {
            for (uint32_t layer = 0; layer < t->desc.layers; ++layer) {
                const std::vector<float> gpu = download(*t, layer);
                std::vector<double> cpu(gpu.size());
                const auto& slices = p.sliceDepth[layer / 16];
                for (uint32_t y = 0; y < t->desc.height; ++y)
                    for (uint32_t x = 0; x < t->desc.width; ++x)
                        cpu[size_t{y} * t->desc.width + x] = slices.At(layer % 16, x, y);
                if (layer % 16 == 0 || layer == t->desc.layers - 1)
                    ExpectSameDepths("SliceDepth", gpu, cpu);
            }
        }
        if (const vk::TargetImage* t = targets->Find(TargetId::Normals)) {
            const std::vector<float> gpu = download(*t, 0);
            double worst = 0.0;
            size_t off = 0, count = 0;
            for (uint32_t i = 0; i < t->desc.width * t->desc.height; ++i) {
                if (reference::IsSky(p.viewDepth[0].texels[i])) continue;
                double diff = 0.0;
                for (int ch = 0; ch < 3; ++ch)
                    diff =
                        std::max(diff, double(std::abs(gpu[4 * i + ch] - p.normals.texels[i][ch])));
                worst = std::max(worst, diff);
                if (diff > 2e-3 && off < 4 && std::getenv("HBAO_TEST_VERBOSE")) {
                    std::printf("      (%u,%u) z %.4f gpu (%.4f %.4f %.4f) cpu (%.4f %.4f %.4f)\n",
                                i % t->desc.width, i / t->desc.width, p.viewDepth[0].texels[i],
                                gpu[4 * i], gpu[4 * i + 1], gpu[4 * i + 2], p.normals.texels[i].x,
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
        if (const vk::TargetImage* t = targets->Find(TargetId::SliceAO)) {
            std::vector<double> gpuAll, cpuAll;
            for (uint32_t slice = 0; slice < 16; ++slice) {
                const std::vector<float> gpu = download(*t, slice);
                for (uint32_t y = 0; y < t->desc.height; ++y) {
                    for (uint32_t x = 0; x < t->desc.width; ++x) {
                        const uint32_t fx = 4 * x + slice % 4, fy = 4 * y + slice / 4;
                        if (fx >= c.width || fy >= c.height) continue;
                        gpuAll.push_back(gpu[size_t{y} * t->desc.width + x]);
                        cpuAll.push_back(p.sliceAO.At(slice, x, y));
                    }
                }
            }
            check("CoarseAO", Compare(gpuAll, cpuAll));
        }
        if (const vk::TargetImage* t = targets->Find(TargetId::AO)) {
            const std::vector<float> gpu = download(*t, 0);
            check("Reinterleave", Compare({gpu.begin(), gpu.end()}, p.ao.texels));
        }
        if (const vk::TargetImage* t = targets->Find(TargetId::BlurredX)) {
            const std::vector<float> gpu = download(*t, 0);
            check("BlurX", Compare({gpu.begin(), gpu.end()}, p.blurX.texels));
        }
    }

    // The tile ranges LinearizeDepth records: nearest and farthest non-sky view depth of every
    // 32x32 tile, or the reset values for a tile of sky.
    void CompareTiles(const vk::TargetSet& targets, const reference::Image<double>& depth) {
        const uint32_t tilesX = (depth.width + 31) / 32, tilesY = (depth.height + 31) / 32;
        ASSERT_EQ(targets.tileCount, tilesX * tilesY);
        const std::vector<uint32_t> keys =
            Device().DownloadBuffer(targets.tiles, targets.tileCount * 2 * sizeof(uint32_t));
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
                    wrong += keys[tile] != 0xffffffffu || keys[targets.tileCount + tile] != 0u;
                } else {
                    wrong += std::abs(decode(keys[tile]) - nearest) > 2e-4 * std::abs(nearest);
                    wrong += std::abs(decode(keys[targets.tileCount + tile]) - farthest) >
                             2e-4 * std::abs(farthest);
                }
            }
        }
        std::printf("    %-12s %u tiles, %zu all sky, %zu wrong\n", "Tiles", targets.tileCount,
                    skyTiles, wrong);
        EXPECT_EQ(wrong, 0u);
    }

    vk::Context* context_ = nullptr;
};

TEST_F(VulkanConformance, DefaultsWithFp32Storage) {
    Case c;
    c.name = "defaults-fp32";
    c.camera = Courtyard(Convention::D3D, 1.5);
    c.parameters = Fp32();
    Run(c);
}

TEST_F(VulkanConformance, EightStepsBlurTwoSharpnessProfile) {
    Case c;
    c.name = "steps8-blur2-profile";
    c.camera = Courtyard(Convention::Vulkan, 1.5);
    c.parameters = Fp32();
    c.parameters.stepCount = StepCount::Eight;
    c.parameters.blur.radius = BlurRadius::Two;
    c.parameters.blur.sharpness = 8.0f;
    c.parameters.blur.sharpnessProfile = BlurSharpnessProfile{true, 3.0f, 2.0f, 20.0f};
    Run(c);
}

TEST_F(VulkanConformance, NoBlurMultiplyBlend) {
    Case c;
    c.name = "noblur-multiply";
    c.camera = Courtyard(Convention::GL, 1.5);
    c.parameters = Fp32();
    c.parameters.blur.enable = false;
    c.parameters.powerExponent = 3.0f;
    c.options.output.blendMode = BlendMode::MultiplyRGB;
    Run(c);
}

TEST_F(VulkanConformance, DualLayer) {
    Case c;
    c.name = "dual-layer";
    c.scene = scenes::FigureBeforeWall();
    c.camera = scenes::LookAt(Convention::D3D, {0, 0.6, -1}, {0, 0.4, 6}, 60, 1.5, 0.1, 100);
    c.parameters = Fp32();
    c.parameters.radius = 1.5f;
    c.parameters.enableDualLayerAO = true;
    c.options.provideSecondLayer = true;
    Run(c);
}

TEST_F(VulkanConformance, InputNormalsAndDepthFeatures) {
    Case c;
    c.name = "normals-fg-bg-threshold-border";
    c.camera = Courtyard(Convention::ReversedZ, 1.5);
    c.parameters = Fp32();
    c.parameters.foregroundAO = ForegroundAO{true, 6.0f};
    c.parameters.backgroundAO = BackgroundAO{true, 12.0f};
    c.parameters.depthThreshold = DepthThreshold{true, 20.0f, 3.0f};
    c.parameters.depthClampMode = DepthClampMode::ClampToBorder;
    c.options.inputNormals = true;
    Run(c);
}

TEST_F(VulkanConformance, OrthographicViewDepths) {
    Case c;
    c.name = "ortho-view-depths";
    c.camera =
        scenes::LookAt(Convention::Orthographic, {-6, 6, -6}, {0, 0, 3}, 0, 1.5, 0.1, 40, 14.0);
    c.parameters = Fp32();
    c.parameters.radius = 1.0f;
    c.options.depthType = DepthType::ViewDepths;
    Run(c);
}

TEST_F(VulkanConformance, DefaultFp16StorageAndRgba8Output) {
    Case c;
    c.name = "fp16-rgba8";
    c.camera = Courtyard(Convention::InfiniteFar, 1.5);
    c.parameters.radius = 2.5f;
    c.outputFormat = VK_FORMAT_R8G8B8A8_UNORM;
    Run(c);
}

TEST_F(VulkanConformance, DebugNormalViews) {
    for (bool given : {false, true}) {
        Case c;
        c.name = given ? "debug-normals-given" : "debug-normals";
        c.camera = Courtyard(Convention::D3D, 1.5);
        c.options.inputNormals = given;
        c.options.output.renderMask = given ? RenderMask::DebugNormalY : RenderMask::DebugNormals;
        Run(c);
    }
}

// Custom blend states go through the graphics composite: the default (dst * AO), a write mask,
// and constant / reverse-subtract / max on a multisampled output without blur.
TEST_F(VulkanConformance, CustomBlendComposite) {
    Case c;
    c.name = "custom-multiply";
    c.camera = Courtyard(Convention::D3D, 1.5);
    c.parameters = Fp32();
    c.options.output.blendMode = BlendMode::Custom;
    Run(c);
    c.name = "custom-red-only";
    c.options.output.customBlend.blendEnable = false;
    c.options.output.customBlend.writeMask = 0x1;
    Run(c);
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
    c.options.viewport = Viewport{true, 5, 3, 80, 56, 0.0f, 1.0f};
    Run(c);
}

TEST_F(VulkanConformance, MultisampledInputAndOutput) {
    Case c;
    c.name = "msaa-in4-out4";
    c.camera = Courtyard(Convention::D3D, 1.5);
    c.parameters = Fp32();
    c.inputSamples = 4;
    c.outputSamples = 4;
    c.options.output.blendMode = BlendMode::MultiplyRGB;
    Run(c);
    c.name = "msaa-debug-normals-out4";
    c.inputSamples = 1;
    c.outputSamples = 4;
    c.options.output.renderMask = RenderMask::DebugNormalX;
    Run(c);
}

// Only the viewport is processed and written; the rest of the output keeps its clear colour
// (the reference leaves it too, and the whole image is compared).
TEST_F(VulkanConformance, ViewportSubRectangle) {
    Case c;
    c.name = "viewport";
    c.width = 96;
    c.height = 64;
    c.camera = Courtyard(Convention::D3D, 75.0 / 50.0);
    c.parameters = Fp32();
    c.options.viewport = Viewport{true, 13, 7, 75, 50, 0.0f, 1.0f};
    Run(c);
}

// Tiles of sky, beyond the depth threshold and with a sub-pixel radius are skipped by CoarseAO and
// the blur; the result must be the reference's all the same.
TEST_F(VulkanConformance, TileSkippingChangesNothing) {
    Case c;
    c.name = "tile-skipping";
    c.width = 320;
    c.height = 192;
    c.camera = scenes::LookAt(Convention::D3D, {0, 1.5, -6}, {0, 4, 4}, 60, 320.0 / 192, 0.1, 100);
    c.parameters = Fp32();
    c.parameters.depthThreshold = DepthThreshold{true, 9.0f, 4.0f};
    Run(c);
    c.name = "tile-skipping-radius";
    c.parameters = Fp32();
    c.parameters.radius = 0.05f;  // under a pixel beyond a few metres
    Run(c);
}

TEST_F(VulkanConformance, OddSizes) {
    for (auto [w, h] : {std::pair{1u, 1u}, {3u, 7u}, {641u, 359u}}) {
        Case c;
        c.name = "odd-" + std::to_string(w) + "x" + std::to_string(h);
        c.width = w;
        c.height = h;
        c.camera = Courtyard(Convention::D3D, double(w) / h);
        c.parameters = Fp32();
        Run(c);
    }
}

// Steady state: the same frame again creates nothing; a resize creates the new size's targets
// once, and going back reuses the first size's.
TEST_F(VulkanConformance, ResizeSequenceAndSteadyState) {
    Case c;
    c.camera = Courtyard(Convention::D3D, 1.5);
    c.parameters = Fp32();
    c.name = "resize-96x64";
    Run(c);
    const ContextStatistics first = context_->GetStatistics();
    Run(c);
    const ContextStatistics again = context_->GetStatistics();
    EXPECT_EQ(again.pipelinesCreated, first.pipelinesCreated);
    EXPECT_EQ(again.imagesCreated, first.imagesCreated);
    EXPECT_EQ(again.memoryAllocations, first.memoryAllocations);
    EXPECT_EQ(again.renderCalls, first.renderCalls + 1);
    c.name = "resize-64x40";
    c.width = 64;
    c.height = 40;
    c.camera = Courtyard(Convention::D3D, 1.6);
    Run(c);
    const ContextStatistics resized = context_->GetStatistics();
    EXPECT_GT(resized.imagesCreated, again.imagesCreated);
    EXPECT_EQ(resized.pipelinesCreated, again.pipelinesCreated) << "pipelines are size-independent";
    c.name = "resize-back-96x64";
    c.width = 96;
    c.height = 64;
    c.camera = Courtyard(Convention::D3D, 1.5);
    Run(c);
    EXPECT_EQ(context_->GetStatistics().imagesCreated, resized.imagesCreated);
    EXPECT_GT(context_->GetAllocatedGpuMemoryBytes(), 0u);
}

// Bad input returns the core's status codes before anything is recorded: the command buffer
// stays valid (it is submitted afterwards, under the validation layer).
TEST(VulkanBadInput, IsRefusedAndLeavesTheCommandBufferUsable) {
    VulkanTestDevice& d = Device();
    ASSERT_TRUE(d.ok()) << d.error();
    d.ClearValidationMessages();
    vk::Context* context = CreateTestContext();
    ASSERT_NE(context, nullptr);

    TestImage depth = d.CreateImage(VK_FORMAT_D32_SFLOAT, 32, 32, VK_IMAGE_USAGE_SAMPLED_BIT);
    std::vector<float> ones(32 * 32, 0.5f);
    d.Upload(depth, ones.data(), ones.size() * 4, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
    TestImage out =
        d.CreateImage(VK_FORMAT_R32G32B32A32_SFLOAT, 32, 32, VK_IMAGE_USAGE_STORAGE_BIT);
    TestImage badFormat =
        d.CreateImage(VK_FORMAT_R16G16_SFLOAT, 32, 32, VK_IMAGE_USAGE_STORAGE_BIT);
    const float clear[4] = {0, 0, 0, 1};
    d.Clear(out, clear, VK_IMAGE_LAYOUT_GENERAL);
    d.Clear(badFormat, clear, VK_IMAGE_LAYOUT_GENERAL);

    const auto camera = scenes::LookAt(Convention::D3D, {0, 2, -4}, {0, 0, 2}, 60, 1, 0.1, 100);
    vk::InputData input;
    input.depth.projection = scenes::ToProjection(camera);
    input.depthTexture = {depth.image,
                          depth.view,
                          VK_FORMAT_D32_SFLOAT,
                          VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,
                          {32, 32, 1}};
    vk::OutputData output;
    output.target = {
        out.image, out.view, VK_FORMAT_R32G32B32A32_SFLOAT, VK_IMAGE_LAYOUT_GENERAL, {32, 32, 1}};
    struct Bad {
        const char* name;
        void (*mutate)(vk::InputData&, vk::OutputData&, const TestImage&);
        Status status;
    };
    const Bad cases[] = {
        {"null depth view",
         [](vk::InputData& i, vk::OutputData&, const TestImage&) {
             i.depthTexture.view = VK_NULL_HANDLE;
         },
         Status::NullArgument},
        {"null output view",
         [](vk::InputData&, vk::OutputData& o, const TestImage&) {
             o.target.view = VK_NULL_HANDLE;
         },
         Status::NullArgument},
        {"output not GENERAL",
         [](vk::InputData&, vk::OutputData& o, const TestImage&) {
             o.target.layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
         },
         Status::InvalidImageLayout},
        {"depth in a write layout",
         [](vk::InputData& i, vk::OutputData&, const TestImage&) {
             i.depthTexture.layout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
         },
         Status::InvalidImageLayout},
        {"unsupported output format",
         [](vk::InputData&, vk::OutputData& o, const TestImage& b) {
             o.target = {
                 b.image, b.view, VK_FORMAT_R16G16_SFLOAT, VK_IMAGE_LAYOUT_GENERAL, {32, 32, 1}};
         },
         Status::UnsupportedTextureFormat},
        {"viewport outside",
         [](vk::InputData& i, vk::OutputData&, const TestImage&) {
             i.depth.viewport = Viewport{true, 16, 16, 32, 8, 0.0f, 1.0f};
         },
         Status::InvalidViewportDimensions},
        {"normals without a texture",
         [](vk::InputData& i, vk::OutputData&, const TestImage&) { i.normals.enable = true; },
         Status::NullArgument},
        {"dual layer without a second layer",
         [](vk::InputData&, vk::OutputData&, const TestImage&) {}, Status::NoSecondLayerProvided},
    };
    for (const Bad& c : cases) {
        vk::InputData in = input;
        vk::OutputData o = output;
        c.mutate(in, o, badFormat);
        Parameters p;
        p.enableDualLayerAO = std::string(c.name) == "dual layer without a second layer";
        Result r;
        d.Submit([&](VkCommandBuffer cb) { r = context->RenderAO(cb, in, p, o); });
        EXPECT_EQ(r.status, c.status) << c.name << ": " << r.detail;
        EXPECT_GT(std::string(r.detail).size(), 5u) << c.name;
    }
    Result r;
    d.Submit([&](VkCommandBuffer) {
        r = context->RenderAO(VK_NULL_HANDLE, input, Parameters{}, output);
    });
    EXPECT_EQ(r.status, Status::NullArgument);
    EXPECT_EQ(context->GetStatistics().renderCalls, 0u) << "nothing was recorded";
    context->Release();
    for (TestImage* image : {&depth, &out, &badFormat})
        d.Destroy(*image);
    std::string messages;
    for (const std::string& m : d.validationMessages())
        messages += m + "\n";
    EXPECT_TRUE(d.validationMessages().empty()) << messages;
}

TEST(VulkanBadInput, CreateContextChecksItsArguments) {
    VulkanTestDevice& d = Device();
    ASSERT_TRUE(d.ok()) << d.error();
    vk::Context* context = reinterpret_cast<vk::Context*>(0x1);
    vk::ContextCreateInfo info;
    Result r = vk::CreateContext(info, &context);
    EXPECT_EQ(r.status, Status::NullArgument);
    EXPECT_EQ(context, nullptr);
    info.instance = d.instance();
    info.physicalDevice = d.physicalDevice();
    info.device = d.device();
    info.headerVersion.minor += 1;
    EXPECT_EQ(vk::CreateContext(info, &context).status, Status::VersionMismatch);
    info.headerVersion = kHeaderVersion;
    info.heap.allocate = [](size_t bytes, size_t, void*) -> void* { return ::operator new(bytes); };
    EXPECT_EQ(vk::CreateContext(info, &context).status, Status::NullArgument);
    info.heap.deallocate = [](void* p, void*) { ::operator delete(p); };
    info.maxCallsInFlight = 0;
    EXPECT_EQ(vk::CreateContext(info, &context).status, Status::ParameterOutOfRange);
    info.maxCallsInFlight = 2;
    ASSERT_TRUE(vk::CreateContext(info, &context).Ok()) << "a custom heap is used";
    context->Release();
    EXPECT_EQ(vk::CreateContext(info, nullptr).status, Status::NullArgument);
}

// Timestamps on request: one entry per pass of the plan, read back after the GPU finished.
TEST(VulkanTimings, EveryPassIsTimed) {
    VulkanTestDevice& d = Device();
    ASSERT_TRUE(d.ok()) << d.error();
    d.ClearValidationMessages();
    vk::Context* context = CreateTestContext(true);
    ASSERT_NE(context, nullptr);
    Result r;
    PassTimings timings;
    ASSERT_TRUE(context->GetTimings(&timings).Ok());
    EXPECT_FALSE(timings.valid) << "nothing rendered yet";

    const auto camera = scenes::LookAt(Convention::D3D, {-2, 3, -6}, {0, 1, 4}, 60, 1.5, 0.1, 100);
    const auto scene = scenes::Render(scenes::Courtyard(), camera, {48, 32, 1, 0.0f, 1.0f});
    TestImage depth = d.CreateImage(VK_FORMAT_D32_SFLOAT, 48, 32, VK_IMAGE_USAGE_SAMPLED_BIT);
    d.Upload(depth, scene.hardwareDepth.texels.data(), 48 * 32 * 4,
             VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
    TestImage out =
        d.CreateImage(VK_FORMAT_R16G16B16A16_SFLOAT, 48, 32, VK_IMAGE_USAGE_STORAGE_BIT);
    const float clear[4] = {1, 1, 1, 1};
    d.Clear(out, clear, VK_IMAGE_LAYOUT_GENERAL);
    vk::InputData input;
    input.depth.projection = scenes::ToProjection(camera);
    input.depthTexture = {depth.image,
                          depth.view,
                          VK_FORMAT_D32_SFLOAT,
                          VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,
                          {48, 32, 1}};
    vk::OutputData output;
    output.target = {
        out.image, out.view, VK_FORMAT_R16G16B16A16_SFLOAT, VK_IMAGE_LAYOUT_GENERAL, {48, 32, 1}};
    for (int frame = 0; frame < 2; ++frame) {
        d.Submit(
            [&](VkCommandBuffer cb) { r = context->RenderAO(cb, input, Parameters{}, output); });
        ASSERT_TRUE(r.Ok()) << r.detail;
    }
    ASSERT_TRUE(context->GetTimings(&timings).Ok());
    ASSERT_TRUE(timings.valid);
    EXPECT_EQ(timings.call, 1u) << "the newest finished call";
    EXPECT_EQ(timings.count, 4u) << "linearize (+ deinterleave), AO (+ normals), 2 blurs";
    EXPECT_STREQ(timings.passes[1].pass, "CoarseAO");
    double sum = 0.0;
    for (uint32_t i = 0; i < timings.count; ++i) {
        EXPECT_GE(timings.passes[i].milliseconds, 0.0);
        sum += timings.passes[i].milliseconds;
    }
    EXPECT_DOUBLE_EQ(sum, timings.totalMilliseconds);
    EXPECT_GT(timings.totalMilliseconds, 0.0);
    context->Release();
    d.Destroy(depth);
    d.Destroy(out);
    EXPECT_TRUE(d.validationMessages().empty()) << d.validationMessages().front();
}

}  // namespace
}  // namespace hbao::testing

// Recording in steady state: several views in one command buffer must not share per-call state,
// and a repeated frame allocates nothing on the CPU and creates nothing on the GPU.
#include <gtest/gtest.h>
#include <hbao/Vulkan.h>

#include "AllocationCounter.h"
#include "ProceduralScene.h"
#include "Reference/Reference.h"
#include "VulkanTestDevice.h"

namespace hbao::testing {
namespace {

using reference::Float4;
using reference::Image;

struct Frame {
    TestImage depth, out;
    vk::InputData input;
    vk::OutputData output;
    scenes::RenderedScene scene;
    scenes::Camera camera;
};

Frame MakeFrame(VulkanTestDevice& d, uint32_t w, uint32_t h) {
    Frame f;
    f.camera =
        scenes::LookAt(scenes::Convention::D3D, {-2, 3, -6}, {0, 1, 4}, 60, 0.5 * w / h, 0.1, 100);
    f.scene = scenes::Render(scenes::Courtyard(), f.camera, {w, h, 1, 0.0f, 1.0f});
    f.depth = d.CreateImage(VK_FORMAT_D32_SFLOAT, w, h, VK_IMAGE_USAGE_SAMPLED_BIT);
    d.Upload(f.depth, f.scene.hardwareDepth.texels.data(), size_t{w} * h * 4,
             VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
    f.out = d.CreateImage(VK_FORMAT_R32G32B32A32_SFLOAT, w, h, VK_IMAGE_USAGE_STORAGE_BIT);
    const float clear[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    d.Clear(f.out, clear, VK_IMAGE_LAYOUT_GENERAL);
    f.input.depth.projection = scenes::ToProjection(f.camera);
    f.input.depthTexture = {f.depth.image,
                            f.depth.view,
                            VK_FORMAT_D32_SFLOAT,
                            VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,
                            {w, h, 1}};
    f.output.target = {
        f.out.image, f.out.view, VK_FORMAT_R32G32B32A32_SFLOAT, VK_IMAGE_LAYOUT_GENERAL, {w, h, 1}};
    return f;
}

vk::Context* MakeContext(VulkanTestDevice& d) {
    vk::ContextCreateInfo info;
    info.instance = d.instance();
    info.physicalDevice = d.physicalDevice();
    info.device = d.device();
    info.queueFamilyIndex = d.queueFamily();
    vk::Context* context = nullptr;
    const Result r = vk::CreateContext(info, &context);
    EXPECT_TRUE(r.Ok()) << r.detail;
    return context;
}

// Split screen: the left and right halves of one depth buffer, with different parameters, recorded
// into one command buffer. Each half must equal the reference's, so neither call's constants
// overwrote the other's.
TEST(VulkanSteadyState, TwoViewsInOneCommandBufferDoNotRace) {
    VulkanTestDevice d;
    ASSERT_TRUE(d.ok()) << d.error();
    vk::Context* context = MakeContext(d);
    ASSERT_NE(context, nullptr);
    const uint32_t w = 128, h = 48;
    Frame f = MakeFrame(d, w, h);
    Parameters left, right;
    left.radius = 1.5f;
    right.radius = 3.0f;
    right.powerExponent = 3.0f;
    vk::InputData leftInput = f.input, rightInput = f.input;
    leftInput.depth.viewport = Viewport{true, 0, 0, w / 2, h, 0.0f, 1.0f};
    rightInput.depth.viewport = Viewport{true, w / 2, 0, w / 2, h, 0.0f, 1.0f};
    Result a, b;
    d.Submit([&](VkCommandBuffer cb) {
        a = context->RenderAO(cb, leftInput, left, f.output);
        b = context->RenderAO(cb, rightInput, right, f.output);
    });
    ASSERT_TRUE(a.Ok() && b.Ok()) << a.detail << b.detail;

    Image<Float4> expected(w, h, 1, Float4{0.5f, 0.5f, 0.5f, 1.0f});
    reference::Intermediates passes;
    reference::Inputs in;
    in.depth = leftInput.depth;
    in.depthTexture = &f.scene.hardwareDepth;
    ASSERT_TRUE(reference::Render(in, left, {OutputDesc{}, &expected}, &passes).Ok());
    in.depth = rightInput.depth;
    ASSERT_TRUE(reference::Render(in, right, {OutputDesc{}, &expected}, &passes).Ok());
    const std::vector<float> gpu =
        d.Download(f.out.image, VK_FORMAT_R32G32B32A32_SFLOAT, w, h, 0, VK_IMAGE_LAYOUT_GENERAL);
    double worst = 0.0;
    for (uint32_t i = 0; i < w * h; ++i)
        worst = std::max(worst, double(std::abs(gpu[4 * i] - expected.texels[i].r)));
    std::printf("    split screen: max |diff| %.2f/255\n", worst * 255.0);
    EXPECT_LE(worst, 4.0 / 255.0);
    context->Release();
    d.Destroy(f.depth);
    d.Destroy(f.out);
    EXPECT_TRUE(d.validationMessages().empty()) << d.validationMessages().front();
}

// The second identical frame: no C++ allocation inside RenderAO, no Vulkan object created.
TEST(VulkanSteadyState, RepeatedFrameAllocatesNothing) {
    VulkanTestDevice d(false);  // no validation layer: its own C++ allocations would count
    ASSERT_TRUE(d.ok()) << d.error();
    vk::Context* context = MakeContext(d);
    ASSERT_NE(context, nullptr);
    Frame f = MakeFrame(d, 96, 64);
    Parameters p;
    Result r;
    d.Submit([&](VkCommandBuffer cb) { r = context->RenderAO(cb, f.input, p, f.output); });
    ASSERT_TRUE(r.Ok()) << r.detail;
    const ContextStatistics before = context->GetStatistics();
    size_t allocations = 0;
    d.Submit([&](VkCommandBuffer cb) {
        StartCountingAllocations();
        r = context->RenderAO(cb, f.input, p, f.output);
        allocations = StopCountingAllocations();
    });
    ASSERT_TRUE(r.Ok()) << r.detail;
    EXPECT_EQ(allocations, 0u) << "C++ allocations during a steady-state RenderAO";
    const ContextStatistics after = context->GetStatistics();
    EXPECT_EQ(after.pipelinesCreated, before.pipelinesCreated);
    EXPECT_EQ(after.imagesCreated, before.imagesCreated);
    EXPECT_EQ(after.memoryAllocations, before.memoryAllocations);
    // The counter itself works: a first frame at a new size allocates.
    Frame g = MakeFrame(d, 64, 40);
    d.Submit([&](VkCommandBuffer cb) {
        StartCountingAllocations();
        r = context->RenderAO(cb, g.input, p, g.output);
        allocations = StopCountingAllocations();
    });
    EXPECT_GT(allocations, 0u);
    context->Release();
    for (TestImage* image : {&f.depth, &f.out, &g.depth, &g.out})
        d.Destroy(*image);
}

}  // namespace
}  // namespace hbao::testing

// The Vulkan backend's own behaviour, beside the conformance suite (Tests/Conformance), on
// lavapipe (or the GPU present) with the Khronos validation layer: bad input is refused before
// anything is recorded, and CreateContext checks its arguments.
#include <gtest/gtest.h>
#include <hbao/Vulkan.h>

#include <string>
#include <vector>

#include "ProceduralScene.h"
#include "VulkanTestDevice.h"

namespace hbao::testing {
namespace {

using scenes::Convention;

VulkanTestDevice& Device() {
    static VulkanTestDevice device;
    return device;
}

// A context on the test device; null (with the reason in the test log) when creation fails.
vk::Context* CreateTestContext() {
    vk::ContextCreateInfo info;
    info.instance = Device().instance();
    info.physicalDevice = Device().physicalDevice();
    info.device = Device().device();
    info.queueFamilyIndex = Device().queueFamily();
    vk::Context* context = nullptr;
    const Result r = vk::CreateContext(info, &context);
    EXPECT_TRUE(r.Ok()) << StatusName(r.status) << ": " << r.detail;
    return context;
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
        {"depth info with 4 samples for a 1-sample image",
         [](vk::InputData& i, vk::OutputData&, const TestImage&) {
             i.depthTexture.info.sampleCount = 4;
         },
         Status::InvalidDepthTextureSampleCount},
        {"depth info larger than the image",
         [](vk::InputData& i, vk::OutputData& o, const TestImage&) {
             i.depthTexture.info = {64, 48, 1};
             o.target.info = {64, 48, 1};
         },
         Status::InvalidDepthTextureResolution},
        {"output view also the depth input",
         [](vk::InputData& i, vk::OutputData& o, const TestImage&) {
             i.depthTexture.view = o.target.view;
         },
         Status::OutputAliasesInput},
        {"output image also the depth input",
         [](vk::InputData& i, vk::OutputData& o, const TestImage&) {
             i.depthTexture.image = o.target.image;
         },
         Status::OutputAliasesInput},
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

// A queue family the physical device does not have is refused naming the field and the count,
// with or without timestamps (the only feature that reads the family's properties).
TEST(VulkanBadInput, CreateContextRefusesAQueueFamilyTheDeviceLacks) {
    VulkanTestDevice& d = Device();
    ASSERT_TRUE(d.ok()) << d.error();
    uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(d.physicalDevice(), &familyCount, nullptr);
    ASSERT_LT(familyCount, 77u);
    vk::ContextCreateInfo info;
    info.instance = d.instance();
    info.physicalDevice = d.physicalDevice();
    info.device = d.device();
    const std::string expected = "createInfo.queueFamilyIndex = 77, but the physical device has " +
                                 std::to_string(familyCount) +
                                 (familyCount == 1 ? " queue family" : " queue families");
    for (const bool timestamps : {false, true}) {
        SCOPED_TRACE(timestamps ? "with timestamps" : "without timestamps");
        info.enableTimestamps = timestamps;
        info.queueFamilyIndex = 77;
        vk::Context* context = reinterpret_cast<vk::Context*>(0x1);
        const Result r = vk::CreateContext(info, &context);
        EXPECT_EQ(r.status, Status::ParameterOutOfRange) << r.detail;
        EXPECT_EQ(std::string(r.detail), expected);
        EXPECT_EQ(context, nullptr);
        info.queueFamilyIndex = familyCount;
        EXPECT_EQ(vk::CreateContext(info, &context).status, Status::ParameterOutOfRange)
            << "one past the last family";
        info.queueFamilyIndex = d.queueFamily();
        ASSERT_TRUE(vk::CreateContext(info, &context).Ok()) << "the device's own family";
        context->Release();
    }
}

}  // namespace
}  // namespace hbao::testing

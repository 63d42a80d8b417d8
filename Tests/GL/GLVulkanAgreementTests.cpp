// The GL and Vulkan backends on the same depth buffer and parameters must agree within 2/255 on
// every pixel: GL through llvmpipe on EGL, Vulkan through lavapipe with the validation
// layer. Both are Mesa's LLVM JIT here, so they agree exactly; each case prints its largest
// difference, and the bound leaves room for drivers that round differently.
#include <gtest/gtest.h>
#include <hbao/GL.h>
#include <hbao/Vulkan.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

#include "GLTestDevice.h"
#include "ProceduralScene.h"
#include "VulkanTestDevice.h"

namespace hbao::testing {
namespace {

constexpr uint32_t kWidth = 160, kHeight = 90;

struct AgreementCase {
    const char* name;
    Parameters parameters;
    bool secondLayer = false;
    DepthType depthType = DepthType::HardwareDepths;
};

void PrintTo(const AgreementCase& c, std::ostream* os) {
    *os << c.name;
}

std::vector<float> RunVulkan(const scenes::RenderedScene& scene, const scenes::Camera& camera,
                             const AgreementCase& c) {
    static VulkanTestDevice device;
    EXPECT_TRUE(device.ok()) << device.error();
    if (!device.ok()) return {};
    device.ClearValidationMessages();
    vk::ContextCreateInfo info;
    info.instance = device.instance();
    info.physicalDevice = device.physicalDevice();
    info.device = device.device();
    info.queueFamilyIndex = device.queueFamily();
    vk::Context* context = nullptr;
    Result r = vk::CreateContext(info, &context);
    EXPECT_TRUE(r.Ok()) << r.detail;
    if (!r.Ok()) return {};
    const bool view = c.depthType == DepthType::ViewDepths;
    const VkFormat format = view ? VK_FORMAT_R32_SFLOAT : VK_FORMAT_D32_SFLOAT;
    const VkImageLayout layout = view ? VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL
                                      : VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL;
    const auto& data = view ? scene.viewDepth : scene.hardwareDepth;
    const auto& secondData = view ? scene.secondViewDepth : scene.secondHardwareDepth;
    TestImage depth = device.CreateImage(format, kWidth, kHeight, VK_IMAGE_USAGE_SAMPLED_BIT);
    device.Upload(depth, data.texels.data(), data.texels.size() * 4, layout);
    TestImage second;
    vk::InputData input;
    input.depth.type = c.depthType;
    input.depth.projection = scenes::ToProjection(camera);
    input.depthTexture = {depth.image, depth.view, format, layout, {kWidth, kHeight, 1}};
    if (c.secondLayer) {
        second = device.CreateImage(format, kWidth, kHeight, VK_IMAGE_USAGE_SAMPLED_BIT);
        device.Upload(second, secondData.texels.data(), secondData.texels.size() * 4, layout);
        input.secondDepthTexture = {
            second.image, second.view, format, layout, {kWidth, kHeight, 1}};
    }
    TestImage out = device.CreateImage(VK_FORMAT_R32G32B32A32_SFLOAT, kWidth, kHeight,
                                       VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
    const float clear[4] = {0.25f, 0.5f, 0.75f, 0.5f};
    device.Clear(out, clear, VK_IMAGE_LAYOUT_GENERAL);
    vk::OutputData output;
    output.target = {out.image,
                     out.view,
                     VK_FORMAT_R32G32B32A32_SFLOAT,
                     VK_IMAGE_LAYOUT_GENERAL,
                     {kWidth, kHeight, 1}};
    device.Submit(
        [&](VkCommandBuffer cb) { r = context->RenderAO(cb, input, c.parameters, output); });
    EXPECT_TRUE(r.Ok()) << StatusName(r.status) << ": " << r.detail;
    std::vector<float> result = device.Download(out.image, VK_FORMAT_R32G32B32A32_SFLOAT, kWidth,
                                                kHeight, 0, VK_IMAGE_LAYOUT_GENERAL);
    context->Release();
    for (TestImage* image : {&depth, &second, &out})
        if (image->image != VK_NULL_HANDLE) device.Destroy(*image);
    EXPECT_TRUE(device.validationMessages().empty()) << "Vulkan validation messages";
    return result;
}

std::vector<float> RunGL(const scenes::RenderedScene& scene, const scenes::Camera& camera,
                         const AgreementCase& c) {
    static GLTestDevice device;
    EXPECT_TRUE(device.ok()) << device.error();
    if (!device.ok()) return {};
    device.ClearMessages();
    gl::ContextCreateInfo info;
    info.getProcAddress = &GLTestDevice::GetProcAddress;
    gl::Context* context = nullptr;
    Result r = gl::CreateContext(info, &context);
    EXPECT_TRUE(r.Ok()) << r.detail;
    if (!r.Ok()) return {};
    const bool view = c.depthType == DepthType::ViewDepths;
    const GLenum format = view ? GL_R32F : GL_DEPTH_COMPONENT32F;
    const auto& data = view ? scene.viewDepth : scene.hardwareDepth;
    const auto& secondData = view ? scene.secondViewDepth : scene.secondHardwareDepth;
    const GLuint depth = device.CreateTexture2D(format, kWidth, kHeight, data.texels.data(), 1);
    GLuint second = 0;
    gl::InputData input;
    input.depth.type = c.depthType;
    input.depth.projection = scenes::ToProjection(camera);
    input.depthTexture = {GL_TEXTURE_2D, depth, {kWidth, kHeight, 1}};
    if (c.secondLayer) {
        second = device.CreateTexture2D(format, kWidth, kHeight, secondData.texels.data(), 1);
        input.secondDepthTexture = {GL_TEXTURE_2D, second, {kWidth, kHeight, 1}};
    }
    std::vector<float> clear;
    for (uint32_t i = 0; i < kWidth * kHeight; ++i)
        clear.insert(clear.end(), {0.25f, 0.5f, 0.75f, 0.5f});
    const GLuint out = device.CreateTexture2D(GL_RGBA32F, kWidth, kHeight, clear.data(), 4);
    const GLuint framebuffer = device.CreateFramebuffer(out);
    gl::OutputData output;
    output.target.framebuffer = framebuffer;
    output.target.info = {kWidth, kHeight, 1};
    r = context->RenderAO(input, c.parameters, output);
    EXPECT_TRUE(r.Ok()) << StatusName(r.status) << ": " << r.detail;
    std::vector<float> result = device.Download(out, GL_RGBA, kWidth, kHeight);
    context->Release();
    device.DeleteFramebuffer(framebuffer);
    for (GLuint t : {depth, second, out})
        if (t != 0) device.DeleteTexture(t);
    EXPECT_TRUE(device.messages().empty()) << "GL debug messages";
    return result;
}

class GLVulkanAgreement : public ::testing::TestWithParam<AgreementCase> {};

TEST_P(GLVulkanAgreement, OutputsWithinTwo255ths) {
    const AgreementCase& c = GetParam();
    // Vulkan's convention for both: the same matrix, the same memory rows.
    const scenes::Camera camera = scenes::LookAt(scenes::Convention::Vulkan, {-2, 3, -6}, {0, 1, 4},
                                                 60, double(kWidth) / kHeight, 0.1, 100);
    const scenes::RenderedScene scene =
        scenes::Render(scenes::Courtyard(), camera, {kWidth, kHeight, 1, 0.0f, 1.0f});
    const std::vector<float> vulkan = RunVulkan(scene, camera, c);
    const std::vector<float> gl = RunGL(scene, camera, c);
    ASSERT_EQ(vulkan.size(), size_t{kWidth} * kHeight * 4);
    ASSERT_EQ(gl.size(), vulkan.size());
    double worst = 0.0, sum = 0.0;
    for (size_t i = 0; i < gl.size(); ++i) {
        const double d = std::abs(double(gl[i]) - double(vulkan[i]));
        worst = std::max(worst, std::isnan(d) ? 1.0 : d);
        sum += d;
    }
    std::printf("    %-14s GL vs Vulkan: max |diff| %.2f/255, mean %.4f/255\n", c.name,
                worst * 255.0, 255.0 * sum / double(gl.size()));
    EXPECT_LE(worst, 2.0 / 255.0);
    // Both wrote AO (not left the clear colour): the courtyard has occluded pixels.
    float darkest = 1.0f;
    for (size_t i = 0; i < gl.size(); i += 4)
        darkest = std::min(darkest, gl[i]);
    EXPECT_LT(darkest, 0.8f);
}

AgreementCase Make(const char* name, void (*edit)(AgreementCase&)) {
    AgreementCase c;
    c.name = name;
    c.parameters.radius = 2.0f;
    edit(c);
    return c;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, GLVulkanAgreement,
    ::testing::Values(Make("default", [](AgreementCase&) {}),
                      Make("fp32-steps8",
                           [](AgreementCase& c) {
                               c.parameters.depthStorage = DepthStorage::FP32;
                               c.parameters.stepCount = StepCount::Eight;
                           }),
                      Make("dual-layer",
                           [](AgreementCase& c) {
                               c.parameters.enableDualLayerAO = true;
                               c.secondLayer = true;
                           }),
                      Make("view-depths-noblur",
                           [](AgreementCase& c) {
                               c.depthType = DepthType::ViewDepths;
                               c.parameters.blur.enable = false;
                           }),
                      Make("border-profile",
                           [](AgreementCase& c) {
                               c.parameters.depthClampMode = DepthClampMode::ClampToBorder;
                               c.parameters.blur.sharpnessProfile.enable = true;
                               c.parameters.blur.sharpnessProfile.foregroundViewDepth = 2.0f;
                               c.parameters.blur.sharpnessProfile.backgroundViewDepth = 20.0f;
                           })),
    [](const ::testing::TestParamInfo<AgreementCase>& param) {
        std::string name = param.param.name;
        std::replace(name.begin(), name.end(), '-', '_');
        return name;
    });

}  // namespace
}  // namespace hbao::testing

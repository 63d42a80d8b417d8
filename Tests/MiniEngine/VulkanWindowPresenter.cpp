// The windowed mode on Vulkan: a swapchain on the GLFW window; each frame's views are recorded,
// the image shown is blitted into the acquired swapchain image, Dear ImGui's Vulkan backend draws
// the panel over it, and the image is presented (and copied out for --screenshot). One frame in
// flight: the mini-engine favours simplicity.
#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "MiniEngine.h"
#include "WindowPresenter.h"

namespace hbao::mini {

namespace {

void CheckImGuiVk(VkResult r) {
    if (r != VK_SUCCESS) std::fprintf(stderr, "error: Dear ImGui's Vulkan backend: %d\n", r);
}

// The swapchain and what draws into it: the frame is blitted in, the panel drawn over it.
class Swapchain {
public:
    Swapchain(RenderDevice& device, GLFWwindow* window, uint32_t width, uint32_t height)
        : device_(device) {
        Check(glfwCreateWindowSurface(device.instance(), window, nullptr, &surface_),
              "glfwCreateWindowSurface");
        VkBool32 present = VK_FALSE;
        Check(vkGetPhysicalDeviceSurfaceSupportKHR(device.physicalDevice(), device.queueFamily(),
                                                   surface_, &present),
              "vkGetPhysicalDeviceSurfaceSupportKHR");
        if (!present) throw VulkanError("--window: the queue family cannot present to the window");
        VkSurfaceCapabilitiesKHR caps;
        Check(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(device.physicalDevice(), surface_, &caps),
              "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");
        uint32_t count = 0;
        Check(vkGetPhysicalDeviceSurfaceFormatsKHR(device.physicalDevice(), surface_, &count,
                                                   nullptr),
              "vkGetPhysicalDeviceSurfaceFormatsKHR");
        std::vector<VkSurfaceFormatKHR> formats(count);
        Check(vkGetPhysicalDeviceSurfaceFormatsKHR(device.physicalDevice(), surface_, &count,
                                                   formats.data()),
              "vkGetPhysicalDeviceSurfaceFormatsKHR");
        if (formats.empty()) throw VulkanError("--window: the surface offers no format");
        format_ = formats[0].format;
        VkColorSpaceKHR space = formats[0].colorSpace;
        // UNORM: the frame's 8-bit values are shown as they are written to the PNGs.
        for (const VkSurfaceFormatKHR& f : formats) {
            if (f.format == VK_FORMAT_B8G8R8A8_UNORM || f.format == VK_FORMAT_R8G8B8A8_UNORM) {
                format_ = f.format;
                space = f.colorSpace;
                break;
            }
        }
        extent_ =
            caps.currentExtent.width != UINT32_MAX ? caps.currentExtent : VkExtent2D{width, height};
        VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
        info.surface = surface_;
        info.minImageCount = std::max(2u, caps.minImageCount);
        if (caps.maxImageCount != 0)
            info.minImageCount = std::min(info.minImageCount, caps.maxImageCount);
        info.imageFormat = format_;
        info.imageColorSpace = space;
        info.imageExtent = extent_;
        info.imageArrayLayers = 1;
        info.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                          VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
        info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
        info.preTransform = caps.currentTransform;
        info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
        info.presentMode = VK_PRESENT_MODE_FIFO_KHR;
        info.clipped = VK_TRUE;
        Check(vkCreateSwapchainKHR(device.device(), &info, nullptr, &swapchain_),
              "vkCreateSwapchainKHR");
        Check(vkGetSwapchainImagesKHR(device.device(), swapchain_, &count, nullptr),
              "vkGetSwapchainImagesKHR");
        images_.resize(count);
        Check(vkGetSwapchainImagesKHR(device.device(), swapchain_, &count, images_.data()),
              "vkGetSwapchainImagesKHR");
        minImageCount_ = info.minImageCount;

        // The panel's render pass: keeps the blitted frame, ends ready to present.
        VkAttachmentDescription attachment{};
        attachment.format = format_;
        attachment.samples = VK_SAMPLE_COUNT_1_BIT;
        attachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
        attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        attachment.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
        attachment.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        attachment.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        attachment.finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
        VkAttachmentReference reference{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
        VkSubpassDescription subpass{};
        subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
        subpass.colorAttachmentCount = 1;
        subpass.pColorAttachments = &reference;
        VkRenderPassCreateInfo passInfo{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
        passInfo.attachmentCount = 1;
        passInfo.pAttachments = &attachment;
        passInfo.subpassCount = 1;
        passInfo.pSubpasses = &subpass;
        Check(vkCreateRenderPass(device.device(), &passInfo, nullptr, &renderPass_),
              "vkCreateRenderPass");
        for (VkImage image : images_) {
            VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
            viewInfo.image = image;
            viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
            viewInfo.format = format_;
            viewInfo.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
            VkImageView view = VK_NULL_HANDLE;
            Check(vkCreateImageView(device.device(), &viewInfo, nullptr, &view),
                  "vkCreateImageView");
            views_.push_back(view);
            VkFramebufferCreateInfo fbInfo{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
            fbInfo.renderPass = renderPass_;
            fbInfo.attachmentCount = 1;
            fbInfo.pAttachments = &view;
            fbInfo.width = extent_.width;
            fbInfo.height = extent_.height;
            fbInfo.layers = 1;
            VkFramebuffer fb = VK_NULL_HANDLE;
            Check(vkCreateFramebuffer(device.device(), &fbInfo, nullptr, &fb),
                  "vkCreateFramebuffer");
            framebuffers_.push_back(fb);
        }
        VkSemaphoreCreateInfo semInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        Check(vkCreateSemaphore(device.device(), &semInfo, nullptr, &acquired_),
              "vkCreateSemaphore");
        Check(vkCreateSemaphore(device.device(), &semInfo, nullptr, &rendered_),
              "vkCreateSemaphore");
        VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        Check(vkCreateFence(device.device(), &fenceInfo, nullptr, &fence_), "vkCreateFence");
        VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 4};
        VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        poolInfo.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
        poolInfo.maxSets = 4;
        poolInfo.poolSizeCount = 1;
        poolInfo.pPoolSizes = &size;
        Check(vkCreateDescriptorPool(device.device(), &poolInfo, nullptr, &descriptorPool_),
              "vkCreateDescriptorPool");
        screenshot_ = device.CreateHostBuffer(VkDeviceSize{extent_.width} * extent_.height * 4,
                                              VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    }

    ~Swapchain() {
        const VkDevice d = device_.device();
        vkDeviceWaitIdle(d);
        device_.Destroy(screenshot_);
        if (descriptorPool_ != VK_NULL_HANDLE) vkDestroyDescriptorPool(d, descriptorPool_, nullptr);
        if (fence_ != VK_NULL_HANDLE) vkDestroyFence(d, fence_, nullptr);
        if (rendered_ != VK_NULL_HANDLE) vkDestroySemaphore(d, rendered_, nullptr);
        if (acquired_ != VK_NULL_HANDLE) vkDestroySemaphore(d, acquired_, nullptr);
        for (VkFramebuffer fb : framebuffers_)
            vkDestroyFramebuffer(d, fb, nullptr);
        for (VkImageView v : views_)
            vkDestroyImageView(d, v, nullptr);
        if (renderPass_ != VK_NULL_HANDLE) vkDestroyRenderPass(d, renderPass_, nullptr);
        if (swapchain_ != VK_NULL_HANDLE) vkDestroySwapchainKHR(d, swapchain_, nullptr);
        if (surface_ != VK_NULL_HANDLE) vkDestroySurfaceKHR(device_.instance(), surface_, nullptr);
    }

    ImGui_ImplVulkan_InitInfo ImGuiInfo() const {
        ImGui_ImplVulkan_InitInfo info{};
        info.Instance = device_.instance();
        info.PhysicalDevice = device_.physicalDevice();
        info.Device = device_.device();
        info.QueueFamily = device_.queueFamily();
        info.Queue = device_.queue();
        info.DescriptorPool = descriptorPool_;
        info.MinImageCount = minImageCount_;
        info.ImageCount = static_cast<uint32_t>(images_.size());
        info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
        info.CheckVkResultFn = CheckImGuiVk;
        return info;
    }
    VkRenderPass renderPass() const { return renderPass_; }
    VkExtent2D extent() const { return extent_; }

    // Acquires an image, records `recordFrame` (the frame's views) then the blit of `shown` and
    // the panel, submits and presents. With `screenshotPath` the presented image is also saved.
    template <typename Record>
    void Present(Record recordFrame, const GpuImage& shown, const std::string& screenshotPath) {
        const VkDevice d = device_.device();
        uint32_t index = 0;
        Check(vkAcquireNextImageKHR(d, swapchain_, 60'000'000'000ull, acquired_, VK_NULL_HANDLE,
                                    &index),
              "vkAcquireNextImageKHR");
        VkCommandBuffer cb = device_.BeginCommands();
        recordFrame(cb);
        const VkImage target = images_[index];
        TransitionImage(cb, shown.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_GENERAL,
                        VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
        TransitionImage(cb, target, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                        VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
        VkImageBlit blit{};
        blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        blit.srcOffsets[1] = {static_cast<int32_t>(shown.width), static_cast<int32_t>(shown.height),
                              1};
        blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        blit.dstOffsets[1] = {static_cast<int32_t>(extent_.width),
                              static_cast<int32_t>(extent_.height), 1};
        vkCmdBlitImage(cb, shown.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target,
                       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_NEAREST);
        TransitionImage(cb, shown.image, VK_IMAGE_ASPECT_COLOR_BIT,
                        VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_GENERAL);
        TransitionImage(cb, target, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                        VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
        VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
        begin.renderPass = renderPass_;
        begin.framebuffer = framebuffers_[index];
        begin.renderArea = {{0, 0}, extent_};
        vkCmdBeginRenderPass(cb, &begin, VK_SUBPASS_CONTENTS_INLINE);
        ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cb);
        vkCmdEndRenderPass(cb);
        const bool capture = !screenshotPath.empty();
        if (capture) {
            TransitionImage(cb, target, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                            VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
            VkBufferImageCopy region{};
            region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.imageExtent = {extent_.width, extent_.height, 1};
            vkCmdCopyImageToBuffer(cb, target, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                   screenshot_.buffer, 1, &region);
            TransitionImage(cb, target, VK_IMAGE_ASPECT_COLOR_BIT,
                            VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
        }
        Check(vkEndCommandBuffer(cb), "vkEndCommandBuffer");
        const VkPipelineStageFlags wait = VK_PIPELINE_STAGE_ALL_COMMANDS_BIT;
        VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
        submit.waitSemaphoreCount = 1;
        submit.pWaitSemaphores = &acquired_;
        submit.pWaitDstStageMask = &wait;
        submit.commandBufferCount = 1;
        submit.pCommandBuffers = &cb;
        submit.signalSemaphoreCount = 1;
        submit.pSignalSemaphores = &rendered_;
        Check(vkResetFences(d, 1, &fence_), "vkResetFences");
        Check(vkQueueSubmit(device_.queue(), 1, &submit, fence_), "vkQueueSubmit");
        VkPresentInfoKHR presentInfo{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
        presentInfo.waitSemaphoreCount = 1;
        presentInfo.pWaitSemaphores = &rendered_;
        presentInfo.swapchainCount = 1;
        presentInfo.pSwapchains = &swapchain_;
        presentInfo.pImageIndices = &index;
        const VkResult presented = vkQueuePresentKHR(device_.queue(), &presentInfo);
        device_.WaitForGpu(fence_, {shown.width, shown.height}, "vkWaitForFences");
        vkFreeCommandBuffers(d, device_.commandPool(), 1, &cb);
        if (presented != VK_SUBOPTIMAL_KHR) Check(presented, "vkQueuePresentKHR");
        if (capture) SaveScreenshot(screenshotPath);
    }

private:
    void SaveScreenshot(const std::string& path) const {
        const bool bgr = format_ == VK_FORMAT_B8G8R8A8_UNORM || format_ == VK_FORMAT_B8G8R8A8_SRGB;
        WriteScreenshot(path, extent_.width, extent_.height,
                        static_cast<const uint8_t*>(screenshot_.mapped), bgr, false);
    }

    RenderDevice& device_;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkExtent2D extent_{};
    uint32_t minImageCount_ = 2;
    std::vector<VkImage> images_;
    std::vector<VkImageView> views_;
    std::vector<VkFramebuffer> framebuffers_;
    VkRenderPass renderPass_ = VK_NULL_HANDLE;
    VkSemaphore acquired_ = VK_NULL_HANDLE, rendered_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
    VkDescriptorPool descriptorPool_ = VK_NULL_HANDLE;
    GpuBuffer screenshot_;
};

class VulkanWindow final : public WindowPresenter {
public:
    VulkanWindow(const MainOptions& o, GLFWwindow* window) {
        uint32_t extensionCount = 0;
        const char** extensions = glfwGetRequiredInstanceExtensions(&extensionCount);
        if (extensions == nullptr) throw std::runtime_error("--window: GLFW has no Vulkan surface");
        engine_ = std::make_unique<MiniEngine>(MakeEngineOptions(
            o, true, std::vector<const char*>(extensions, extensions + extensionCount)));
        swapchain_ = std::make_unique<Swapchain>(engine_->Device(), window, o.width, o.height);
        try {
            glfwBackend_ = ImGui_ImplGlfw_InitForVulkan(window, true);
            ImGui_ImplVulkan_InitInfo info = swapchain_->ImGuiInfo();
            vulkanBackend_ = ImGui_ImplVulkan_Init(&info, swapchain_->renderPass());
            if (!glfwBackend_ || !vulkanBackend_)
                throw std::runtime_error(
                    "--window: Dear ImGui's GLFW or Vulkan backend did not start");
            VkCommandBuffer cb = engine_->Device().BeginCommands();
            ImGui_ImplVulkan_CreateFontsTexture(cb);
            engine_->Device().SubmitAndWait(cb);
            ImGui_ImplVulkan_DestroyFontUploadObjects();
        } catch (...) {
            Close();
            throw;
        }
    }
    ~VulkanWindow() override { Close(); }

    FrameEngine& Engine() override { return *engine_; }
    void NewImGuiFrame() override { ImGui_ImplVulkan_NewFrame(); }

    Result Present(const FrameRequest& request, ShownImage shown,
                   const std::string& screenshotPath) override {
        engine_->Renderer()->Resize(request.width, request.height);
        const FrameTargets& t = engine_->Renderer()->targets();
        const GpuImage& image = shown == ShownImage::Ao        ? t.ao
                                : shown == ShownImage::Normals ? t.debugNormals
                                                               : t.composite;
        Result status;
        swapchain_->Present([&](VkCommandBuffer cb) { status = engine_->RecordViews(cb, request); },
                            image, screenshotPath);
        return status;
    }

    void Close() override {
        if (vulkanBackend_) ImGui_ImplVulkan_Shutdown();
        if (glfwBackend_) ImGui_ImplGlfw_Shutdown();
        vulkanBackend_ = glfwBackend_ = false;
        swapchain_.reset();
    }

private:
    std::unique_ptr<MiniEngine> engine_;
    std::unique_ptr<Swapchain> swapchain_;
    bool glfwBackend_ = false, vulkanBackend_ = false;
};

}  // namespace

std::unique_ptr<WindowPresenter> StartVulkanWindow(const MainOptions& options, GLFWwindow* window) {
    return std::make_unique<VulkanWindow>(options, window);
}

}  // namespace hbao::mini

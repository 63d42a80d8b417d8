// The windowed mode, for a person tuning the AO: a GLFW window showing the frame's AO over the
// lit image (or the AO, the lit image, the normals), an orbit/fly camera, and a Dear ImGui panel
// with every r.HBAO.* variable as a control, a console line taking the plugin's commands, and
// the per-pass GPU timings. One frame in flight: the mini-engine favours simplicity.
#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <hbao_plugin/ConsoleCommands.h>
#include <hbao_plugin/ConsoleVariables.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <glm/geometric.hpp>
#include <memory>
#include <string>
#include <vector>

#include "CommandLine.h"
#include "PngWriter.h"

namespace hbao::mini {

namespace {

void CheckImGuiVk(VkResult r) {
    if (r != VK_SUCCESS) std::fprintf(stderr, "error: Dear ImGui's Vulkan backend: %d\n", r);
}

struct GlfwSession {
    GLFWwindow* window = nullptr;
    GlfwSession(uint32_t width, uint32_t height) {
        glfwSetErrorCallback(
            [](int, const char* what) { std::fprintf(stderr, "GLFW: %s\n", what); });
        if (!glfwInit())
            throw std::runtime_error(
                "--window: GLFW could not start (no display? run under xvfb-run, or set "
                "DISPLAY)");
        if (!glfwVulkanSupported()) {
            glfwTerminate();
            throw std::runtime_error("--window: GLFW finds no Vulkan loader");
        }
        glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
        glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
        window = glfwCreateWindow(static_cast<int>(width), static_cast<int>(height),
                                  "HBAO+ mini-engine", nullptr, nullptr);
        if (window == nullptr) {
            glfwTerminate();
            throw std::runtime_error("--window: glfwCreateWindow failed");
        }
    }
    ~GlfwSession() {
        glfwDestroyWindow(window);
        glfwTerminate();
    }
};

// The swapchain and what draws into it: the frame is blitted in, the panel drawn over it.
class Presenter {
public:
    Presenter(RenderDevice& device, GLFWwindow* window, uint32_t width, uint32_t height)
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

    ~Presenter() {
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
        Check(vkWaitForFences(d, 1, &fence_, VK_TRUE, 60'000'000'000ull), "vkWaitForFences");
        vkFreeCommandBuffers(d, device_.commandPool(), 1, &cb);
        if (presented != VK_SUBOPTIMAL_KHR) Check(presented, "vkQueuePresentKHR");
        if (capture) SaveScreenshot(screenshotPath);
    }

private:
    void SaveScreenshot(const std::string& path) const {
        const bool bgr = format_ == VK_FORMAT_B8G8R8A8_UNORM || format_ == VK_FORMAT_B8G8R8A8_SRGB;
        reference::Image<reference::Float4> image(extent_.width, extent_.height);
        const auto* p = static_cast<const uint8_t*>(screenshot_.mapped);
        for (size_t i = 0; i < image.texels.size(); ++i) {
            const float a = p[4 * i] / 255.0f, b = p[4 * i + 1] / 255.0f, c = p[4 * i + 2] / 255.0f;
            image.texels[i] =
                bgr ? reference::Float4{c, b, a, 1.0f} : reference::Float4{a, b, c, 1.0f};
        }
        if (!WriteRgb(path, image)) throw std::runtime_error("--screenshot: cannot write " + path);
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

// Orbit (left drag, wheel) around a target; fly (W/A/S/D/Q/E) moves eye and target together.
struct OrbitCamera {
    glm::dvec3 target{0.0};
    double distance = 10.0, yaw = 0.0, pitch = 0.0;
    double yfov = 1.0472, nearPlane = 0.05, farPlane = 0.0;

    void StartFrom(const ViewCamera& camera, const GltfScene& scene) {
        const glm::dvec3 centre = (scene.boundsMin + scene.boundsMax) * 0.5;
        // Orbit around the point of the view axis nearest the scene's centre.
        distance = std::max(glm::dot(centre - camera.eye, camera.forward), 1.0);
        target = camera.eye + camera.forward * distance;
        yaw = std::atan2(-camera.forward.x, -camera.forward.z);
        pitch = std::asin(std::clamp(-camera.forward.y, -1.0, 1.0));
    }
    glm::dvec3 Eye() const {
        const glm::dvec3 back(std::sin(yaw) * std::cos(pitch), std::sin(pitch),
                              std::cos(yaw) * std::cos(pitch));
        return target + back * distance;
    }
    ViewCamera View(double aspect) const {
        ViewCamera c = LookAtCamera(Eye(), target, yfov, aspect, nearPlane, farPlane);
        c.name = "orbit";
        return c;
    }
};

constexpr float kPanelMargin = 8.0f;
constexpr float kPanelWidth = 300.0f;  // Tests/SceneTests/ScreenshotCheck.cpp knows this too

struct PanelState {
    int shown = 0;  // 0 AO over lit, 1 AO, 2 lit, 3 normals
    char commandLine[256] = {};
    std::vector<std::string> consoleLog;
};

void Execute(MiniEngine& engine, PanelState& panel, const std::string& line) {
    const plugin::CommandResult r =
        plugin::ExecuteCommand(engine.Plugin().Console(), line, plugin::SetBy::Console);
    panel.consoleLog.push_back(std::string("> ").append(line));
    if (!r.output.empty()) panel.consoleLog.push_back(r.output);
    if (panel.consoleLog.size() > 200)
        panel.consoleLog.erase(panel.consoleLog.begin(), panel.consoleLog.end() - 200);
}

void DrawPanel(MiniEngine& engine, PanelState& panel, const PassTimings& timings,
               const ViewCamera& camera) {
    // Top left, a third of the width at most, never taller than the window: the frame stays
    // visible beside it.
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(kPanelMargin, kPanelMargin), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(kPanelWidth, display.y - 2 * kPanelMargin),
                             ImGuiCond_FirstUseEver);
    ImGui::Begin("HBAO+");
    ImGui::PushItemWidth(kPanelWidth * 0.4f);
    const char* shownNames[] = {"AO over lit", "AO", "lit", "normals (debug view)"};
    ImGui::Combo("show", &panel.shown, shownNames, 4);
    ImGui::Text("camera %s", camera.name.c_str());
    if (ImGui::CollapsingHeader("GPU time", ImGuiTreeNodeFlags_DefaultOpen)) {
        if (!timings.valid) ImGui::TextUnformatted("(no timestamps yet)");
        for (uint32_t i = 0; i < timings.count; ++i)
            ImGui::Text("%-16s %7.3f ms", timings.passes[i].pass, timings.passes[i].milliseconds);
        if (timings.valid) ImGui::Text("%-16s %7.3f ms", "total", timings.totalMilliseconds);
    }
    if (ImGui::CollapsingHeader("r.HBAO.*", ImGuiTreeNodeFlags_DefaultOpen)) {
        const plugin::ViewSettings settings = engine.Plugin().Console().Snapshot();
        for (const plugin::ConsoleVariable& v : plugin::ConsoleVariables()) {
            const double value = v.get(settings);
            std::string set;
            switch (v.type) {
                case plugin::ValueType::Bool: {
                    bool on = value != 0.0;
                    if (ImGui::Checkbox(v.name, &on)) set.assign(1, on ? '1' : '0');
                    break;
                }
                case plugin::ValueType::Choice: {
                    int current = 0;
                    for (size_t i = 0; i < v.choices.size(); ++i)
                        if (v.choices[i].value == value) current = static_cast<int>(i);
                    if (ImGui::BeginCombo(v.name, v.choices[current].text)) {
                        for (size_t i = 0; i < v.choices.size(); ++i)
                            if (ImGui::Selectable(v.choices[i].text, int(i) == current))
                                set = v.choices[i].text;
                        ImGui::EndCombo();
                    }
                    break;
                }
                case plugin::ValueType::Int:
                case plugin::ValueType::Float: {
                    float f = static_cast<float>(value);
                    // Unbounded ranges get a drag without limits; the console refuses the rest.
                    const float lo = std::isfinite(v.minimum) ? float(v.minimum) : 0.0f;
                    const float hi = std::isfinite(v.maximum) ? float(v.maximum) : 0.0f;
                    const float speed = std::isfinite(v.maximum) && std::isfinite(v.minimum)
                                            ? float(v.maximum - v.minimum) / 200.0f
                                            : 0.01f;
                    if (ImGui::DragFloat(v.name, &f, speed, lo, hi, "%.3f"))
                        set = std::to_string(f);
                    break;
                }
            }
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", v.help);
            if (!set.empty()) Execute(engine, panel, std::string(v.name) + " " + set);
        }
    }
    if (ImGui::CollapsingHeader("Console", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::BeginChild("log", ImVec2(0, 100), true);
        for (const std::string& line : panel.consoleLog)
            ImGui::TextWrapped("%s", line.c_str());
        ImGui::SetScrollHereY(1.0f);
        ImGui::EndChild();
        if (ImGui::InputText("command", panel.commandLine, sizeof(panel.commandLine),
                             ImGuiInputTextFlags_EnterReturnsTrue)) {
            Execute(engine, panel, panel.commandLine);
            panel.commandLine[0] = '\0';
        }
    }
    ImGui::PopItemWidth();
    ImGui::End();
}

// True when the user moved the camera.
bool MoveCamera(GLFWwindow* window, OrbitCamera& orbit, double dt, glm::dvec2& lastCursor) {
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(window, &x, &y);
    const glm::dvec2 cursor(x, y), delta = cursor - lastCursor;
    lastCursor = cursor;
    if (ImGui::GetIO().WantCaptureMouse || ImGui::GetIO().WantCaptureKeyboard) return false;
    bool moved = false;
    if (glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS &&
        (delta.x != 0.0 || delta.y != 0.0)) {
        moved = true;
        orbit.yaw -= delta.x * 0.005;
        orbit.pitch = std::clamp(orbit.pitch + delta.y * 0.005, -1.5, 1.5);
    }
    const glm::dvec3 forward = glm::normalize(orbit.target - orbit.Eye());
    const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0.0, 1.0, 0.0)));
    const double speed = std::max(orbit.distance, 1.0) * dt;
    glm::dvec3 move(0.0);
    if (glfwGetKey(window, GLFW_KEY_W) == GLFW_PRESS) move += forward;
    if (glfwGetKey(window, GLFW_KEY_S) == GLFW_PRESS) move -= forward;
    if (glfwGetKey(window, GLFW_KEY_D) == GLFW_PRESS) move += right;
    if (glfwGetKey(window, GLFW_KEY_A) == GLFW_PRESS) move -= right;
    if (glfwGetKey(window, GLFW_KEY_E) == GLFW_PRESS) move.y += 1.0;
    if (glfwGetKey(window, GLFW_KEY_Q) == GLFW_PRESS) move.y -= 1.0;
    orbit.target += move * speed;
    return moved || move != glm::dvec3(0.0);
}

double g_scroll = 0.0;

}  // namespace

int RunWindowed(const MainOptions& o) {
    const std::string path = o.scene.empty() ? BundledScenePath() : o.scene;
    GltfScene scene;
    std::string error;
    if (!LoadScene(path, &scene, &error)) {
        std::fprintf(stderr, "error: --scene: %s\n", error.c_str());
        return 2;
    }
    const double aspect = double(o.width) / o.height;
    ViewCamera start;
    if (!ChooseCamera(scene, o.camera, aspect, &start, &error)) {
        std::fprintf(stderr, "error: %s\n", error.c_str());
        return 2;
    }
    GlfwSession glfw(o.width, o.height);
    uint32_t extensionCount = 0;
    const char** extensions = glfwGetRequiredInstanceExtensions(&extensionCount);
    if (extensions == nullptr) throw std::runtime_error("--window: GLFW has no Vulkan surface");
    MiniEngine engine(MakeEngineOptions(
        o, true, std::vector<const char*>(extensions, extensions + extensionCount)));
    if (!RunExecCommands(engine, o.exec)) return 2;
    engine.LoadScene(scene);
    std::printf("  device %s, scene %s; close the window to quit\n",
                engine.Device().properties().deviceName, path.c_str());

    auto presenter = std::make_unique<Presenter>(engine.Device(), glfw.window, o.width, o.height);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the user's files
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForVulkan(glfw.window, true);
    glfwSetScrollCallback(glfw.window, [](GLFWwindow* w, double dx, double dy) {
        ImGui_ImplGlfw_ScrollCallback(w, dx, dy);
        g_scroll += dy;
    });
    ImGui_ImplVulkan_InitInfo info = presenter->ImGuiInfo();
    ImGui_ImplVulkan_Init(&info, presenter->renderPass());
    {
        VkCommandBuffer cb = engine.Device().BeginCommands();
        ImGui_ImplVulkan_CreateFontsTexture(cb);
        engine.Device().SubmitAndWait(cb);
        ImGui_ImplVulkan_DestroyFontUploadObjects();
    }

    OrbitCamera orbit;
    orbit.StartFrom(start, scene);
    orbit.farPlane = 0.0;  // infinite: the orbit may go anywhere
    orbit.nearPlane = std::max(0.01, glm::length(scene.boundsMax - scene.boundsMin) * 1e-4);
    PanelState panel;
    PassTimings timings;
    glm::dvec2 cursor(0.0);
    double lastTime = glfwGetTime();
    int result = 0;
    bool userMoved = false;
    glfwGetCursorPos(glfw.window, &cursor.x, &cursor.y);
    for (uint32_t frame = 0; !glfwWindowShouldClose(glfw.window); ++frame) {
        // With --frames the window closes itself (tests); without, it runs until closed.
        const bool last = o.framesGiven && frame + 1 >= o.frames;
        glfwPollEvents();
        const double now = glfwGetTime();
        userMoved |= MoveCamera(glfw.window, orbit, now - lastTime, cursor);
        lastTime = now;
        if (g_scroll != 0.0) {
            orbit.distance = std::max(orbit.distance * std::pow(0.9, g_scroll), 0.05);
            g_scroll = 0.0;
            userMoved = true;
        }
        // The start camera (the file's, perspective or orthographic) until the user moves it.
        const ViewCamera camera = userMoved ? orbit.View(aspect) : start;

        ImGui_ImplVulkan_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        DrawPanel(engine, panel, timings, camera);
        ImGui::Render();

        FrameRequest request;
        request.camera = camera;
        request.width = o.width;
        request.height = o.height;
        request.gbufferNormals = o.normals == "gbuffer";
        request.debugNormals = panel.shown == 3;
        Result status;
        const auto record = [&](VkCommandBuffer cb) { status = engine.RecordViews(cb, request); };
        engine.Renderer()->Resize(o.width, o.height);
        const FrameTargets& t = engine.Renderer()->targets();
        const GpuImage& shown = panel.shown == 1   ? t.ao
                                : panel.shown == 2 ? t.composite
                                : panel.shown == 3 ? t.debugNormals
                                                   : t.composite;
        if (panel.shown == 2) request.composite = false;  // the lit copy, nothing over it
        presenter->Present(record, shown, last ? o.screenshot : std::string());
        if (!status.Ok()) {
            std::fprintf(stderr, "error: frame %u: %s: %s\n", frame, StatusName(status.status),
                         status.detail);
            result = 1;
            break;
        }
        engine.Plugin().GetTimings(&timings);
        if (last) break;
    }
    ImGui_ImplVulkan_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    presenter.reset();
    if (ReportValidationMessages(engine)) return 3;
    if (result == 0 && !o.screenshot.empty()) std::printf("wrote %s\n", o.screenshot.c_str());
    return result;
}

}  // namespace hbao::mini

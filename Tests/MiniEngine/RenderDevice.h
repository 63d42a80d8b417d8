// The mini-engine's Vulkan device: instance (with the Khronos validation layer on request), a
// physical device chosen the way an engine would (a discrete GPU when present, or the one named),
// one graphics+compute queue, and the few resource helpers the renderer needs. Every Vulkan call
// is checked; a failure throws VulkanError naming the call, caught at the program's top level.
#pragma once

#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace hbao::mini {

struct VulkanError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// How long a frame of `frame`'s size may keep the GPU busy before the wait for it is taken for a
// hang: a minute plus 5 s per megapixel. A CPU device's time grows with the pixels: lavapipe on
// two cores kept the queue busy for 27 s with the main job's three views at 8192x8192 when the
// machine was idle, and for over a minute while it ran other builds. An empty extent: a minute.
double DefaultGpuTimeoutSeconds(VkExtent2D frame);

// Throws VulkanError("what returned VK_...") unless result is VK_SUCCESS.
void Check(VkResult result, const char* what);
const char* ResultName(VkResult result);

struct DeviceOptions {
    std::string gpuName;  // a substring of the device name; empty: discrete first, else the first
    bool validation = false;
    double gpuTimeoutSeconds = 0.0;  // the wait for a frame (--gpu-timeout); 0: DefaultGpuTimeout
    std::vector<const char*> instanceExtensions;  // e.g. the window system's surface extensions
    bool swapchain = false;
};

struct GpuImage {
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    uint32_t width = 0, height = 0;
};

struct GpuBuffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    void* mapped = nullptr;  // host-visible buffers stay mapped
    VkDeviceSize size = 0;
};

class RenderDevice {
public:
    explicit RenderDevice(const DeviceOptions& options);  // throws VulkanError
    ~RenderDevice();
    RenderDevice(const RenderDevice&) = delete;
    RenderDevice& operator=(const RenderDevice&) = delete;

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physicalDevice() const { return physical_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    uint32_t queueFamily() const { return queueFamily_; }
    VkCommandPool commandPool() const { return pool_; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    // maxMemoryAllocationSize: CreateImage and CreateHostBuffer refuse anything larger.
    uint64_t maxAllocationBytes() const { return maxAllocationBytes_; }
    bool timestampsSupported() const { return timestamps_; }
    // Validation-layer messages of warning or error severity seen so far.
    const std::vector<std::string>& validationMessages() const { return messages_; }

    GpuImage CreateImage(VkFormat format, uint32_t width, uint32_t height, VkImageUsageFlags usage);
    GpuBuffer CreateHostBuffer(VkDeviceSize size, VkBufferUsageFlags usage);
    void Destroy(GpuImage& image);
    void Destroy(GpuBuffer& buffer);

    VkCommandBuffer BeginCommands();
    // Submits, waits (WaitForGpu) and frees the command buffer; `frame` is the size of the frame it
    // renders, which sizes the wait.
    void SubmitAndWait(VkCommandBuffer commandBuffer, VkExtent2D frame = {});
    // Waits for `fence`, signalled by a submission that renders a frame of `frame`'s size, for the
    // options' gpuTimeoutSeconds or DefaultGpuTimeoutSeconds. A GPU that has not finished by then
    // is reported hung on stderr and the process exits 1 at once: the submission is still
    // executing, and freeing its command buffer or anything it uses (which throwing an error up
    // through the destructors would do) crashes the driver's queue thread.
    void WaitForGpu(VkFence fence, VkExtent2D frame, const char* what);

    static VkBool32 VKAPI_PTR OnMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                        VkDebugUtilsMessageTypeFlagsEXT types,
                                        const VkDebugUtilsMessengerCallbackDataEXT* data,
                                        void* user);

private:
    uint32_t MemoryType(uint32_t bits, VkMemoryPropertyFlags flags) const;
    void CheckAllocationSize(VkDeviceSize bytes, const std::string& what) const;
    void Release();

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queueFamily_ = 0;
    VkCommandPool pool_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties_{};
    VkPhysicalDeviceMemoryProperties memory_{};
    uint64_t maxAllocationBytes_ = 0;
    double gpuTimeoutSeconds_ = 0.0;
    bool timestamps_ = false;
    std::vector<std::string> messages_;
};

// Records an image layout transition with a full barrier (the mini-engine favours clarity over
// the last microsecond; the library's own barriers are the tight ones).
void TransitionImage(VkCommandBuffer commandBuffer, VkImage image, VkImageAspectFlags aspect,
                     VkImageLayout from, VkImageLayout to);

}  // namespace hbao::mini

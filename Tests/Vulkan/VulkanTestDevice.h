// A headless Vulkan device for the backend tests: the Khronos validation layer on (every message
// of warning or error severity is recorded and fails the test), lavapipe or whatever GPU is
// present, and helpers to upload inputs and read every image back.
#pragma once

#include <vulkan/vulkan.h>

#include <string>
#include <vector>

namespace hbao::testing {

struct TestImage {
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    uint32_t width = 0, height = 0, layers = 1, samples = 1;
};

class VulkanTestDevice {
public:
    // Creates the instance and device; on failure ok() is false and error() says why. Benchmarks
    // pass validation = false.
    explicit VulkanTestDevice(bool validation = true);
    ~VulkanTestDevice();
    VulkanTestDevice(const VulkanTestDevice&) = delete;
    VulkanTestDevice& operator=(const VulkanTestDevice&) = delete;

    bool ok() const { return error_.empty(); }
    // Destroys the device now, with the messenger still listening: the validation layer then
    // reports every object still alive on it.
    void DestroyDevice();
    const std::string& error() const { return error_; }
    const std::vector<std::string>& validationMessages() const { return messages_; }
    void ClearValidationMessages() { messages_.clear(); }
    std::string deviceName() const { return properties_.deviceName; }

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physicalDevice() const { return physical_; }
    VkDevice device() const { return device_; }
    uint32_t queueFamily() const { return queueFamily_; }
    // Whether VK_KHR_pipeline_executable_properties is enabled (benchmark devices, where offered):
    // pipelines made with VK_PIPELINE_CREATE_CAPTURE_STATISTICS_BIT_KHR report the driver's
    // statistics.
    bool pipelineStatistics() const { return pipelineStatistics_; }
    // shaderFloat16 is enabled (benchmark devices only, where the driver offers it).
    bool float16() const { return float16_; }

    // A sampled (input) or storage (output) image; data is row-major texels of the format.
    TestImage CreateImage(VkFormat format, uint32_t width, uint32_t height, VkImageUsageFlags usage,
                          uint32_t samples = 1);
    void Upload(const TestImage& image, const void* data, size_t bytes, VkImageLayout finalLayout);
    void Clear(const TestImage& image, const float colour[4], VkImageLayout finalLayout);
    // Reads one layer back as floats (FP16 and UNORM8 converted), channels as stored.
    std::vector<float> Download(VkImage image, VkFormat format, uint32_t width, uint32_t height,
                                uint32_t layer, VkImageLayout currentLayout);
    void Destroy(TestImage& image);
    std::vector<uint32_t> DownloadBuffer(VkBuffer buffer, size_t bytes);
    // Multisampled images (created with STORAGE and SAMPLED usage): every sample written from
    // `values` (texel-major, `channels` floats per sample) / read back as RGBA floats.
    void UploadSamples(const TestImage& image, const std::vector<float>& values, uint32_t channels,
                       VkImageLayout finalLayout);
    std::vector<float> DownloadSamples(const TestImage& image, VkImageLayout currentLayout);

    // Records with `record`, submits, and waits.
    template <typename Record>
    void Submit(Record record) {
        VkCommandBuffer cb = Begin();
        record(cb);
        EndAndWait(cb);
    }

    // A persistently mapped host-visible buffer.
    struct HelperBuffer {
        VkBuffer buffer = VK_NULL_HANDLE;
        VkDeviceMemory memory = VK_NULL_HANDLE;
        void* mapped = nullptr;
    };
    HelperBuffer CreateHostBuffer(size_t bytes, VkBufferUsageFlags usage);
    void DestroyHostBuffer(HelperBuffer& buffer);

private:
    // Runs one of the helper shaders over the image with the buffer at binding 0 or 1.
    void RunSampleHelper(const uint32_t* code, size_t codeBytes, bool imageIsSource,
                         const TestImage& image, const HelperBuffer& buffer, uint32_t channels);
    VkCommandBuffer Begin();
    void EndAndWait(VkCommandBuffer cb);
    uint32_t MemoryType(uint32_t bits, VkMemoryPropertyFlags flags) const;
    static VKAPI_ATTR VkBool32 VKAPI_CALL
    OnMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT type,
              const VkDebugUtilsMessengerCallbackDataEXT* data, void* user);

    std::string error_;
    std::vector<std::string> messages_;
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties_{};
    VkPhysicalDeviceMemoryProperties memory_{};
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queueFamily_ = 0;
    bool pipelineStatistics_ = false;
    bool float16_ = false;
    VkCommandPool pool_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
};

}  // namespace hbao::testing

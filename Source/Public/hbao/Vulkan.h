// The Vulkan context. It records into the caller's command buffer and submits nothing itself.
#pragma once

#include <hbao/HBAO.h>
#include <vulkan/vulkan.h>

namespace hbao::vk {

struct ContextCreateInfo {
    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    uint32_t queueFamilyIndex = 0;  // the family whose command buffers RenderAO records into
    const VkAllocationCallbacks* allocationCallbacks = nullptr;
    VkPipelineCache pipelineCache = VK_NULL_HANDLE;
    // Optional: where the library finds Vulkan entry points; null uses the loader's exports.
    PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr;
    // How many RenderAO calls may be recorded before the GPU finishes the oldest one (views per
    // frame times frames in flight); sizes the ring of per-call constants.
    uint32_t maxCallsInFlight = 8;
    CustomHeap heap;
    Version headerVersion = kHeaderVersion;
};

// An image the context reads or writes, with the layout it is in when RenderAO records.
struct Texture {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    TextureInfo info;
};

struct InputData {
    DepthDesc depth;
    Texture depthTexture;
    Texture secondDepthTexture;  // image VK_NULL_HANDLE: no second layer
    NormalDesc normals;
    Texture normalTexture;  // read when normals.enable
};

struct OutputData {
    OutputDesc desc;
    Texture target;
};

class Context : public ContextBase {
public:
    virtual Result RenderAO(VkCommandBuffer commandBuffer, const InputData& input,
                            const Parameters& parameters, const OutputData& output) = 0;

protected:
    ~Context() override = default;
};

Result CreateContext(const ContextCreateInfo& createInfo, Context** context);

}  // namespace hbao::vk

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
    // How many RenderAO calls may be recorded before the GPU finishes the oldest one (views per
    // frame times frames in flight); sizes the ring of per-call constants.
    uint32_t maxCallsInFlight = 8;
    // Records a timestamp before the first pass and after each one (GetTimings). Needs a queue
    // family with timestampValidBits > 0.
    bool enableTimestamps = false;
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
    // Contract: the inputs are in a shader-readable layout (SHADER_READ_ONLY_OPTIMAL,
    // DEPTH_(STENCIL_)READ_ONLY_OPTIMAL or GENERAL) and the output, a storage image of format
    // R8G8B8A8_UNORM, R16G16B16A16_SFLOAT or R32G32B32A32_SFLOAT, is in GENERAL. RenderAO first
    // records a barrier that makes all earlier writes visible to its compute shaders and last
    // one that makes its output writes visible to all later commands; layouts are unchanged.
    // Needs VK_KHR_push_descriptor and shaderStorageImageWriteWithoutFormat on the device.
    virtual Result RenderAO(VkCommandBuffer commandBuffer, const InputData& input,
                            const Parameters& parameters, const OutputData& output) = 0;
    // The GPU time of each pass of the newest call whose results are ready, without waiting;
    // timings->valid is false when none is (or timestamps are off).
    virtual Result GetTimings(PassTimings* timings) = 0;
    // The same for one call (counted from 0), if its slot has not been reused and it is ready.
    virtual Result GetCallTimings(uint64_t call, PassTimings* timings) = 0;

protected:
    ~Context() override = default;
};

Result CreateContext(const ContextCreateInfo& createInfo, Context** context);

}  // namespace hbao::vk

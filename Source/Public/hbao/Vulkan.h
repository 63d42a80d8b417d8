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
    BlurPasses blurPasses = BlurPasses::Auto;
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

// A texture is absent (no second layer, no normals) when its view is VK_NULL_HANDLE. Vulkan has no
// query for an image's size or sample count: an input whose `image` is given is refused when it
// holds less memory than an image of its declared format, size and samples needs (a smaller size
// or fewer samples than `info` says); a larger one cannot be told from other usages and is taken
// as given. An output that is one of the inputs (the same view or image) is refused with
// Status::OutputAliasesInput.
using InputData = InputDataOf<Texture>;
using OutputData = OutputDataOf<Texture>;

class Context : public ContextBase {
public:
    using ContextBase::PreCreateTargets;
    // Contract: the inputs are in a shader-readable layout (SHADER_READ_ONLY_OPTIMAL,
    // DEPTH_(STENCIL_)READ_ONLY_OPTIMAL or GENERAL) and the output, a storage image of format
    // R8G8B8A8_UNORM, R16G16B16A16_SFLOAT or R32G32B32A32_SFLOAT, is in GENERAL. RenderAO first
    // records a barrier that makes all earlier writes visible to its compute shaders and last
    // one that makes its output writes visible to all later commands; layouts are unchanged.
    // Needs VK_KHR_push_descriptor and shaderStorageImageWriteWithoutFormat on the device.
    virtual Result RenderAO(VkCommandBuffer commandBuffer, const InputData& input,
                            const Parameters& parameters, const OutputData& output) = 0;

protected:
    ~Context() override = default;
};

Result CreateContext(const ContextCreateInfo& createInfo, Context** context);

}  // namespace hbao::vk

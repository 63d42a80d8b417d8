// The Vulkan context's internal targets: the images and tile buffer of each target layout, kept
// in the core's target cache, and the stand-ins bound where a shader declares a resource its pass
// does not use.
#include <algorithm>

#include "Core/ResultBuilder.h"
#include "RHI/Vulkan/VulkanContextImpl.h"
#include "RHI/Vulkan/VulkanConversions.h"

namespace hbao::vk {

using core::Fail;
using core::Success;
using core::TargetId;

Result ContextImpl::CreateTarget(const core::InternalTarget& desc, TargetImage* image) {
    const VkAllocationCallbacks* alloc = info_.allocationCallbacks;
    image->desc = desc;
    VkImageCreateInfo imageInfo{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    imageInfo.imageType = VK_IMAGE_TYPE_2D;
    imageInfo.format = ToVkFormat(desc.format);
    imageInfo.extent = {desc.width, desc.height, 1};
    imageInfo.mipLevels = 1;
    imageInfo.arrayLayers = desc.layers;
    imageInfo.samples = VK_SAMPLE_COUNT_1_BIT;
    imageInfo.tiling = VK_IMAGE_TILING_OPTIMAL;
    // Transfer source so that the conformance tests can read every pass back.
    imageInfo.usage =
        VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    imageInfo.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkResult r = vkCreateImage(info_.device, &imageInfo, alloc, &image->image);
    if (r != VK_SUCCESS) return VkFail("vkCreateImage", r);
    ++statistics_.imagesCreated;
    VkMemoryRequirements requirements;
    vkGetImageMemoryRequirements(info_.device, image->image, &requirements);
    VkMemoryAllocateInfo allocInfo{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    allocInfo.allocationSize = requirements.size;
    Result found = FindMemoryType(requirements.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT,
                                  &allocInfo.memoryTypeIndex);
    if (!found) found = FindMemoryType(requirements.memoryTypeBits, 0, &allocInfo.memoryTypeIndex);
    if (!found) return found;
    r = vkAllocateMemory(info_.device, &allocInfo, alloc, &image->memory);
    if (r != VK_SUCCESS) {
        return Fail(Status::MemoryAllocationFailed,
                    "vkAllocateMemory(%llu bytes for %s) returned %d",
                    static_cast<unsigned long long>(requirements.size), core::TargetName(desc.id),
                    static_cast<int>(r));
    }
    ++statistics_.memoryAllocations;
    image->bytes = requirements.size;
    r = vkBindImageMemory(info_.device, image->image, image->memory, 0);
    if (r != VK_SUCCESS) return VkFail("vkBindImageMemory", r);
    const bool array = core::IsLayered(desc.id);
    VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    viewInfo.image = image->image;
    viewInfo.viewType = array ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D;
    viewInfo.format = imageInfo.format;
    viewInfo.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, array ? desc.layers : 1};
    r = vkCreateImageView(info_.device, &viewInfo, alloc, &image->view);
    if (r != VK_SUCCESS) return VkFail("vkCreateImageView", r);
    return Success();
}

Result ContextImpl::CreateTargetSet(const core::TargetLayout& layout, uint32_t tileCount,
                                    TargetSet* set) {
    set->tileCount = tileCount;
    if (tileCount > 0) {
        Result r = CreateDeviceBuffer(core::TileBufferBytes(tileCount), &set->tiles,
                                      &set->tilesMemory, &set->tileBytes);
        if (!r) return r;
    }
    for (uint32_t i = 0; i < layout.count; ++i) {
        set->images.push_back(TargetImage{});
        Result r = CreateTarget(layout.targets[i], &set->images.back());
        if (!r) return r;
    }
    return Success();
}

void ContextImpl::DestroyTargets(TargetSet& set) {
    vkDestroyBuffer(info_.device, set.tiles, info_.allocationCallbacks);
    vkFreeMemory(info_.device, set.tilesMemory, info_.allocationCallbacks);
    set.tiles = VK_NULL_HANDLE;
    set.tilesMemory = VK_NULL_HANDLE;
    for (TargetImage& image : set.images) {
        vkDestroyImageView(info_.device, image.view, info_.allocationCallbacks);
        vkDestroyImage(info_.device, image.image, info_.allocationCallbacks);
        vkFreeMemory(info_.device, image.memory, info_.allocationCallbacks);
    }
    set.images.clear();
}

// The largest device-local heap (the largest heap where none is device-local): the most memory
// one set of targets can be given.
uint64_t ContextImpl::LargestTargetHeapBytes() const {
    uint64_t largest = 0, largestLocal = 0;
    for (uint32_t i = 0; i < memory_.memoryHeapCount; ++i) {
        const VkMemoryHeap& heap = memory_.memoryHeaps[i];
        largest = std::max<uint64_t>(largest, heap.size);
        if (heap.flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT)
            largestLocal = std::max<uint64_t>(largestLocal, heap.size);
    }
    return largestLocal != 0 ? largestLocal : largest;
}

Result ContextImpl::FindOrCreateTargets(const core::TargetLayout& layout, uint32_t tileCount,
                                        Targets** targets) {
    // Checked before the cache can retire a set to make room for one that cannot be made.
    const core::TargetLimits limits{properties_.limits.maxImageDimension2D,
                                    "maxImageDimension2D",
                                    properties_.limits.maxImageArrayLayers,
                                    "maxImageArrayLayers",
                                    LargestTargetHeapBytes(),
                                    "largest device-local heap"};
    const Result fits =
        core::CheckTargetLimits(layout, uint64_t{tileCount} * 2 * sizeof(uint32_t), limits);
    if (!fits) return fits;
    return targets_.FindOrCreate(
        layout, tileCount, statistics_.renderCalls,
        [this](const core::TargetLayout& l, uint32_t tiles, TargetSet* set) {
            return CreateTargetSet(l, tiles, set);
        },
        [this](TargetSet& set) { DestroyTargets(set); }, targets);
}

// The compute passes write every output, multisampled ones where the device can (the others need
// the graphics composite); every plan classifies tiles; the blur is fused except on CPU devices,
// where group barriers are slow (BlurPasses).
core::FrameDesc ContextImpl::Capabilities() const {
    core::FrameDesc frame;
    frame.computeWritesMultisampledOutput = storageImageMultisample_;
    frame.fusedBlur = info_.blurPasses == BlurPasses::Fused ||
                      (info_.blurPasses == BlurPasses::Auto &&
                       properties_.deviceType != VK_PHYSICAL_DEVICE_TYPE_CPU);
    return frame;
}

Result ContextImpl::PreCreateTargets(const Parameters& parameters, const PreCreateDesc& views) {
    core::FrameSetup setup;
    Result r = core::PreparePreCreateFrame(parameters, views, Capabilities(), &setup);
    if (!r) return r;
    Targets* targets = nullptr;
    return FindOrCreateTargets(core::BuildTargetLayout(setup.plan), setup.plan.tileCount, &targets);
}

Result ContextImpl::CreateStandIns() {
    Result r = CreateDeviceBuffer(16, &standInBuffer_, &standInBufferMemory_, &standInBufferBytes_);
    if (!r) return r;
    r = CreateTarget({TargetId::Normals, core::TargetFormat::RGBA16F, 1, 1, 1}, &standIn_);
    if (!r) return r;
    VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    viewInfo.image = standIn_.image;
    viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D_ARRAY;
    viewInfo.format = ToVkFormat(core::TargetFormat::RGBA16F);
    viewInfo.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    const VkResult made =
        vkCreateImageView(info_.device, &viewInfo, info_.allocationCallbacks, &standInArrayView_);
    if (made != VK_SUCCESS) return VkFail("vkCreateImageView", made);
    return Success();
}

}  // namespace hbao::vk

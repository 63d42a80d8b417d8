// The Vulkan context's internal targets, visible to the backend's tests (which read them back to
// compare each pass with the CPU reference).
#pragma once

#include <hbao/Vulkan.h>

#include <vector>

#include "Core/TargetLayout.h"

namespace hbao::vk {

struct TargetImage {
    core::InternalTarget desc;
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;  // 2D array for layered targets and depth, else 2D
    VkDeviceSize bytes = 0;
};

// The size-dependent targets of one target layout (viewport size and feature set).
struct TargetSet {
    std::vector<TargetImage> images;
    // Per-tile view-depth ranges (nearest keys, then farthest), written by LinearizeDepth.
    VkBuffer tiles = VK_NULL_HANDLE;
    VkDeviceMemory tilesMemory = VK_NULL_HANDLE;
    uint32_t tileCount = 0;
    VkDeviceSize tileBytes = 0;
    bool initialised = false;  // moved from UNDEFINED to GENERAL by a recorded barrier
    const TargetImage* Find(core::TargetId id) const;
};

// The targets the last RenderAO recorded into, for tests; null when none.
const TargetSet* LastTargetSet(const Context* context);

}  // namespace hbao::vk

// Conversions between the core's terms and Vulkan's: statuses, formats, layouts, blend state,
// descriptor types and the frame description.
#pragma once

#include <hbao/Vulkan.h>

#include "Core/FrameDesc.h"
#include "Core/PassBindings.h"
#include "Core/TargetLayout.h"

namespace hbao::vk {

// VulkanCallFailed naming the call and the VkResult.
Result VkFail(const char* call, VkResult result);

// The GLSL format qualifier of an output format the compute passes write; null for the others.
const char* OutputQualifier(VkFormat format);
VkFormat ToVkFormat(core::TargetFormat format);
bool IsReadableLayout(VkImageLayout layout);
VkBlendFactor ToVk(BlendFactor factor);
VkBlendOp ToVk(BlendOp op);
VkDescriptorType ToDescriptorType(core::SlotAccess access);

// The call's frame, on a backend with the capabilities in `backend` (its computeWrites* and
// classifiesTiles fields).
core::FrameDesc ToFrameDesc(const InputData& input, const OutputData& output,
                            const core::FrameDesc& backend);

}  // namespace hbao::vk

#include "RHI/Vulkan/VulkanConversions.h"

#include "Core/ResultBuilder.h"

namespace hbao::vk {

Result VkFail(const char* call, VkResult result) {
    return core::Fail(Status::VulkanCallFailed, "%s returned VkResult %d", call,
                      static_cast<int>(result));
}

const char* OutputQualifier(VkFormat format) {
    switch (format) {
        case VK_FORMAT_R8G8B8A8_UNORM:
            return "rgba8";
        case VK_FORMAT_R16G16B16A16_SFLOAT:
            return "rgba16f";
        case VK_FORMAT_R32G32B32A32_SFLOAT:
            return "rgba32f";
        default:
            return nullptr;
    }
}

VkFormat ToVkFormat(core::TargetFormat format) {
    switch (format) {
        case core::TargetFormat::R16F:
            return VK_FORMAT_R16_SFLOAT;
        case core::TargetFormat::R32F:
            return VK_FORMAT_R32_SFLOAT;
        case core::TargetFormat::RG16F:
            return VK_FORMAT_R16G16_SFLOAT;
        case core::TargetFormat::RG32F:
            return VK_FORMAT_R32G32_SFLOAT;
        case core::TargetFormat::RGBA16F:
            return VK_FORMAT_R16G16B16A16_SFLOAT;
    }
    return VK_FORMAT_UNDEFINED;
}

bool IsReadableLayout(VkImageLayout layout) {
    return layout == VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL ||
           layout == VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL ||
           layout == VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL ||
           layout == VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL || layout == VK_IMAGE_LAYOUT_GENERAL;
}

VkBlendFactor ToVk(BlendFactor f) {
    switch (f) {
        case BlendFactor::Zero:
            return VK_BLEND_FACTOR_ZERO;
        case BlendFactor::One:
            return VK_BLEND_FACTOR_ONE;
        case BlendFactor::SrcColor:
            return VK_BLEND_FACTOR_SRC_COLOR;
        case BlendFactor::OneMinusSrcColor:
            return VK_BLEND_FACTOR_ONE_MINUS_SRC_COLOR;
        case BlendFactor::SrcAlpha:
            return VK_BLEND_FACTOR_SRC_ALPHA;
        case BlendFactor::OneMinusSrcAlpha:
            return VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
        case BlendFactor::DstColor:
            return VK_BLEND_FACTOR_DST_COLOR;
        case BlendFactor::OneMinusDstColor:
            return VK_BLEND_FACTOR_ONE_MINUS_DST_COLOR;
        case BlendFactor::DstAlpha:
            return VK_BLEND_FACTOR_DST_ALPHA;
        case BlendFactor::OneMinusDstAlpha:
            return VK_BLEND_FACTOR_ONE_MINUS_DST_ALPHA;
        case BlendFactor::ConstantColor:
            return VK_BLEND_FACTOR_CONSTANT_COLOR;
        case BlendFactor::OneMinusConstantColor:
            return VK_BLEND_FACTOR_ONE_MINUS_CONSTANT_COLOR;
    }
    return VK_BLEND_FACTOR_ZERO;
}

VkBlendOp ToVk(BlendOp op) {
    switch (op) {
        case BlendOp::Add:
            return VK_BLEND_OP_ADD;
        case BlendOp::Subtract:
            return VK_BLEND_OP_SUBTRACT;
        case BlendOp::ReverseSubtract:
            return VK_BLEND_OP_REVERSE_SUBTRACT;
        case BlendOp::Min:
            return VK_BLEND_OP_MIN;
        case BlendOp::Max:
            return VK_BLEND_OP_MAX;
    }
    return VK_BLEND_OP_ADD;
}

VkDescriptorType ToDescriptorType(core::SlotAccess access) {
    switch (access) {
        case core::SlotAccess::UniformBuffer:
            return VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        case core::SlotAccess::Sampled:
            return VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        case core::SlotAccess::StorageImage:
            return VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
        case core::SlotAccess::StorageBuffer:
            return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    }
    return VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
}

core::FrameDesc ToFrameDesc(const InputData& input, const OutputData& output,
                            const core::FrameDesc& backend) {
    core::FrameDesc frame = backend;
    frame.depth = input.depth;
    frame.depthTexture = input.depthTexture.info;
    frame.hasSecondDepth = input.secondDepthTexture.view != VK_NULL_HANDLE;
    frame.secondDepthTexture = input.secondDepthTexture.info;
    frame.normals = input.normals;
    frame.normalTexture = input.normalTexture.info;
    frame.output = output.desc;
    frame.outputTexture = output.target.info;
    return frame;
}

}  // namespace hbao::vk

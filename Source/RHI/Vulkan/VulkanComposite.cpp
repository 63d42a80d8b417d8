// The Vulkan context's graphics composite, for what the compute passes cannot write: a custom
// blend state (and an MSAA output on devices without shaderStorageImageMultisample, which the
// context refuses). One render pass per output format and sample count, one framebuffer per
// output view, one pipeline per blend state, all kept.
#include <cstring>

#include "Core/ResultBuilder.h"
#include "RHI/Vulkan/VulkanContextImpl.h"
#include "RHI/Vulkan/VulkanConversions.h"

namespace hbao::vk {

using core::Fail;
using core::Success;

Result ContextImpl::PrepareComposite(const OutputData& output, CompositeObjects* objects) {
    VkRenderPass* pass = &objects->pass;
    VkFramebuffer* framebuffer = &objects->framebuffer;
    VkPipeline* pipeline = &objects->pipeline;
    const VkAllocationCallbacks* alloc = info_.allocationCallbacks;
    const VkFormat format = output.target.format;
    const uint32_t samples = output.target.info.sampleCount;
    *pass = VK_NULL_HANDLE;
    for (const CachedRenderPass& p : renderPasses_)
        if (p.format == format && p.samples == samples) *pass = p.pass;
    if (*pass == VK_NULL_HANDLE) {
        // The output stays in GENERAL: loaded, blended into and stored there.
        VkAttachmentDescription attachment{};
        attachment.format = format;
        attachment.samples = static_cast<VkSampleCountFlagBits>(samples);
        attachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
        attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        attachment.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
        attachment.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        attachment.initialLayout = VK_IMAGE_LAYOUT_GENERAL;
        attachment.finalLayout = VK_IMAGE_LAYOUT_GENERAL;
        VkAttachmentReference colour{0, VK_IMAGE_LAYOUT_GENERAL};
        VkSubpassDescription subpass{};
        subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
        subpass.colorAttachmentCount = 1;
        subpass.pColorAttachments = &colour;
        VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
        info.attachmentCount = 1;
        info.pAttachments = &attachment;
        info.subpassCount = 1;
        info.pSubpasses = &subpass;
        VkResult r = vkCreateRenderPass(info_.device, &info, alloc, pass);
        if (r != VK_SUCCESS) return VkFail("vkCreateRenderPass", r);
        renderPasses_.push_back({format, samples, *pass});
    }
    *framebuffer = VK_NULL_HANDLE;
    for (const CachedFramebuffer& f : framebuffers_)
        if (f.view == output.target.view && f.pass == *pass &&
            f.width == output.target.info.width && f.height == output.target.info.height) {
            *framebuffer = f.framebuffer;
        }
    if (*framebuffer == VK_NULL_HANDLE) {
        VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
        info.renderPass = *pass;
        info.attachmentCount = 1;
        info.pAttachments = &output.target.view;
        info.width = output.target.info.width;
        info.height = output.target.info.height;
        info.layers = 1;
        VkResult r = vkCreateFramebuffer(info_.device, &info, alloc, framebuffer);
        if (r != VK_SUCCESS) return VkFail("vkCreateFramebuffer", r);
        framebuffers_.push_back({output.target.view, info.width, info.height, *pass, *framebuffer});
    }
    const CustomBlendState& blend = output.desc.customBlend;
    *pipeline = VK_NULL_HANDLE;
    for (const CachedBlendPipeline& p : blendPipelines_)
        if (p.pass == *pass && p.samples == samples &&
            std::memcmp(&p.blend, &blend, sizeof(blend)) == 0) {
            *pipeline = p.pipeline;
        }
    if (*pipeline != VK_NULL_HANDLE) return Success();
    Result r = CreateCompositePipeline(*pass, samples, blend, pipeline);
    if (!r) return r;
    blendPipelines_.push_back({*pass, samples, blend, *pipeline});
    return Success();
}

Result ContextImpl::CreateCompositePipeline(VkRenderPass pass, uint32_t samples,
                                            const CustomBlendState& blend, VkPipeline* pipeline) {
    const VkAllocationCallbacks* alloc = info_.allocationCallbacks;

    VkShaderModule modules[2] = {};
    const char* names[2] = {"CompositeVertex", "CompositeFragment"};
    for (int i = 0; i < 2; ++i) {
        Result made = GetShaderModule(names[i], &modules[i]);
        if (!made) return made;
    }
    VkPipelineShaderStageCreateInfo stages[2] = {};
    for (int i = 0; i < 2; ++i) {
        stages[i] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
        stages[i].stage = i == 0 ? VK_SHADER_STAGE_VERTEX_BIT : VK_SHADER_STAGE_FRAGMENT_BIT;
        stages[i].module = modules[i];
        stages[i].pName = "main";
    }
    VkPipelineVertexInputStateCreateInfo vertexInput{
        VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    VkPipelineInputAssemblyStateCreateInfo assembly{
        VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo viewport{
        VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{
        VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = VK_CULL_MODE_NONE;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{
        VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = static_cast<VkSampleCountFlagBits>(samples);
    VkPipelineColorBlendAttachmentState attachment{};
    attachment.blendEnable = blend.blendEnable ? VK_TRUE : VK_FALSE;
    attachment.srcColorBlendFactor = ToVk(blend.srcColorFactor);
    attachment.dstColorBlendFactor = ToVk(blend.dstColorFactor);
    attachment.colorBlendOp = ToVk(blend.colorOp);
    attachment.srcAlphaBlendFactor = ToVk(blend.srcAlphaFactor);
    attachment.dstAlphaBlendFactor = ToVk(blend.dstAlphaFactor);
    attachment.alphaBlendOp = ToVk(blend.alphaOp);
    attachment.colorWriteMask = blend.writeMask;  // same bit order: R, G, B, A
    VkPipelineColorBlendStateCreateInfo blendState{
        VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blendState.attachmentCount = 1;
    blendState.pAttachments = &attachment;
    std::memcpy(blendState.blendConstants, blend.constantColor, sizeof(blend.constantColor));
    const VkDynamicState dynamics[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamics;
    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.stageCount = 2;
    info.pStages = stages;
    info.pVertexInputState = &vertexInput;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pColorBlendState = &blendState;
    info.pDynamicState = &dynamic;
    info.layout = graphicsPipelineLayout_;
    info.renderPass = pass;
    VkResult r =
        vkCreateGraphicsPipelines(info_.device, info_.pipelineCache, 1, &info, alloc, pipeline);
    if (r != VK_SUCCESS) return VkFail("vkCreateGraphicsPipelines", r);
    ++statistics_.pipelinesCreated;
    return Success();
}

void ContextImpl::RecordComposite(VkCommandBuffer commandBuffer, const CallResources& call,
                                  const core::PlannedPass& pass) {
    const core::FrameSetup& setup = *call.setup;
    // Compute results to the fragment shader; then the output as a blended attachment.
    VkMemoryBarrier toGraphics{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    toGraphics.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    toGraphics.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT |
                               VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    vkCmdPipelineBarrier(
        commandBuffer, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
        VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, 0, 1,
        &toGraphics, 0, nullptr, 0, nullptr);
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = call.composite.pass;
    begin.framebuffer = call.composite.framebuffer;
    begin.renderArea = {
        {static_cast<int32_t>(setup.viewportX), static_cast<int32_t>(setup.viewportY)},
        {setup.width, setup.height}};
    vkCmdBeginRenderPass(commandBuffer, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, call.composite.pipeline);
    const VkViewport viewport{static_cast<float>(setup.viewportX),
                              static_cast<float>(setup.viewportY),
                              static_cast<float>(setup.width),
                              static_cast<float>(setup.height),
                              0.0f,
                              1.0f};
    vkCmdSetViewport(commandBuffer, 0, 1, &viewport);
    vkCmdSetScissor(commandBuffer, 0, 1, &begin.renderArea);
    PushBindings(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, graphicsPipelineLayout_, call,
                 pass);
    vkCmdDraw(commandBuffer, 3, 1, 0, 0);
    vkCmdEndRenderPass(commandBuffer);
    RecordTimestamp(commandBuffer, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, call.call,
                    pass.kind);
    VkMemoryBarrier exit{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    exit.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    exit.dstAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
    vkCmdPipelineBarrier(commandBuffer, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                         VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 1, &exit, 0, nullptr, 0, nullptr);
}

}  // namespace hbao::vk

#include "ComputeBaseline.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "HBAOShared.h"

namespace hbao::bench {

namespace {
void Check(VkResult r, const char* what) {
    if (r != VK_SUCCESS)
        throw std::runtime_error(std::string(what) + " failed: " + std::to_string(r));
}
}  // namespace

ComputeBaseline::ComputeBaseline(VkDevice device, VkPhysicalDevice physicalDevice,
                                 const uint32_t* code, size_t bytes, uint32_t groupX,
                                 uint32_t groupY)
    : device_(device), groupX_(groupX), groupY_(groupY) {
    VkDescriptorSetLayoutBinding b[3] = {
        {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {7, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
    VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
    setInfo.bindingCount = 3;
    setInfo.pBindings = b;
    Check(vkCreateDescriptorSetLayout(device, &setInfo, nullptr, &set_),
          "vkCreateDescriptorSetLayout");
    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &set_;
    Check(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &layout_), "vkCreatePipelineLayout");
    VkShaderModuleCreateInfo moduleInfo{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    moduleInfo.codeSize = bytes;
    moduleInfo.pCode = code;
    Check(vkCreateShaderModule(device, &moduleInfo, nullptr, &module_), "vkCreateShaderModule");
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = module_;
    info.stage.pName = "main";
    info.layout = layout_;
    Check(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline_),
          "vkCreateComputePipelines");
    VkSamplerCreateInfo samplerInfo{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    Check(vkCreateSampler(device, &samplerInfo, nullptr, &sampler_), "vkCreateSampler");
    VkQueryPoolCreateInfo q{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    q.queryType = VK_QUERY_TYPE_TIMESTAMP;
    q.queryCount = 2 * kMaxRuns;
    Check(vkCreateQueryPool(device, &q, nullptr, &queries_), "vkCreateQueryPool");
    push_ = reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(
        vkGetDeviceProcAddr(device, "vkCmdPushDescriptorSetKHR"));
    if (push_ == nullptr) throw std::runtime_error("vkCmdPushDescriptorSetKHR is missing");
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(physicalDevice, &props);
    period_ = props.limits.timestampPeriod;
    flushAfterStartStamp_ = props.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
}

ComputeBaseline::~ComputeBaseline() {
    vkDestroyQueryPool(device_, queries_, nullptr);
    vkDestroySampler(device_, sampler_, nullptr);
    vkDestroyPipeline(device_, pipeline_, nullptr);
    vkDestroyShaderModule(device_, module_, nullptr);
    vkDestroyPipelineLayout(device_, layout_, nullptr);
    vkDestroyDescriptorSetLayout(device_, set_, nullptr);
}

void ComputeBaseline::Record(VkCommandBuffer cb, VkBuffer constants, VkDeviceSize constantsBytes,
                             VkImageView depth, VkImageLayout depthLayout, VkImageView output,
                             uint32_t width, uint32_t height, uint32_t runs) {
    recorded_ = std::min(runs, kMaxRuns);
    vkCmdResetQueryPool(cb, queries_, 0, 2 * recorded_);
    VkDescriptorBufferInfo ubo{constants, 0, constantsBytes};
    VkDescriptorImageInfo in{sampler_, depth, depthLayout};
    VkDescriptorImageInfo o{VK_NULL_HANDLE, output, VK_IMAGE_LAYOUT_GENERAL};
    VkWriteDescriptorSet w[3] = {
        {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, VK_NULL_HANDLE, 0, 0, 1,
         VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, nullptr, &ubo, nullptr},
        {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, VK_NULL_HANDLE, 1, 0, 1,
         VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &in, nullptr, nullptr},
        {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, VK_NULL_HANDLE, 7, 0, 1,
         VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, &o, nullptr, nullptr}};
    // What was written before (the depth, the output's clear) is visible to the dispatches.
    VkMemoryBarrier before{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    before.srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
    before.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
    vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                         VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &before, 0, nullptr, 0,
                         nullptr);
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
    push_(cb, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 3, w);
    for (uint32_t i = 0; i < recorded_; ++i) {
        vkCmdWriteTimestamp(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, queries_, 2 * i);
        // lavapipe takes a timestamp at its next flush (a barrier) but runs a dispatch at once:
        // without this, after a render pass the start stamp came after the dispatch (classic
        // HBAO read 0.01 ms in the accuracy benchmark). A GPU waits for nothing there, but the
        // barrier still adds to the measured time, so only a CPU device gets it, as in the
        // library's own timestamps (Source/RHI/Vulkan/VulkanRecording.cpp).
        if (flushAfterStartStamp_) {
            vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                                 VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 0, nullptr, 0, nullptr, 0,
                                 nullptr);
        }
        vkCmdDispatch(cb, (width + groupX_ - 1) / groupX_, (height + groupY_ - 1) / groupY_, 1);
        vkCmdWriteTimestamp(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, queries_, 2 * i + 1);
        VkMemoryBarrier m{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
        m.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
        m.dstAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_MEMORY_READ_BIT;
        vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                             VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                             0, 1, &m, 0, nullptr, 0, nullptr);
    }
}

std::vector<double> ComputeBaseline::Milliseconds() const {
    std::vector<uint64_t> t(2 * recorded_);
    if (recorded_ == 0) return {};
    Check(
        vkGetQueryPoolResults(device_, queries_, 0, 2 * recorded_, t.size() * 8, t.data(),
                              sizeof(uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
        "vkGetQueryPoolResults");
    std::vector<double> ms(recorded_);
    for (uint32_t i = 0; i < recorded_; ++i)
        ms[i] = static_cast<double>(t[2 * i + 1] - t[2 * i]) * period_ * 1e-6;
    return ms;
}

}  // namespace hbao::bench

// The Vulkan context's pipelines: the descriptor-set layouts built from the core's slot table, and
// one compute pipeline per shader variant and switch values, made before a call records.
#include <cstring>

#include "Core/ResultBuilder.h"
#include "RHI/Vulkan/VulkanContextImpl.h"
#include "RHI/Vulkan/VulkanConversions.h"

namespace hbao::vk {

using core::Fail;
using core::Success;

Result ContextImpl::CreateLayouts() {
    const VkAllocationCallbacks* alloc = info_.allocationCallbacks;
    VkSamplerCreateInfo samplerInfo{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    samplerInfo.magFilter = samplerInfo.minFilter = VK_FILTER_NEAREST;
    samplerInfo.addressModeU = samplerInfo.addressModeV = samplerInfo.addressModeW =
        VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    VkResult r = vkCreateSampler(info_.device, &samplerInfo, alloc, &sampler_);
    if (r != VK_SUCCESS) return VkFail("vkCreateSampler", r);

    // The compute passes: every slot, in one push-descriptor set.
    VkDescriptorSetLayoutBinding bindings[core::kSlotCount]{};
    for (uint32_t s = 0; s < core::kSlotCount; ++s) {
        bindings[s].binding = s;
        bindings[s].descriptorCount = 1;
        bindings[s].stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
        bindings[s].descriptorType = ToDescriptorType(core::Slot(s).access);
    }
    VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
    setInfo.bindingCount = core::kSlotCount;
    setInfo.pBindings = bindings;
    r = vkCreateDescriptorSetLayout(info_.device, &setInfo, alloc, &setLayout_);
    if (r != VK_SUCCESS) return VkFail("vkCreateDescriptorSetLayout", r);
    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &setLayout_;
    r = vkCreatePipelineLayout(info_.device, &layoutInfo, alloc, &pipelineLayout_);
    if (r != VK_SUCCESS) return VkFail("vkCreatePipelineLayout", r);

    // The composite: the slots it declares, for its fragment stage.
    const core::PassBindingList composite = core::DeclaredBindings(core::PassKind::Composite);
    VkDescriptorSetLayoutBinding graphicsBindings[core::PassBindingList::kMaxBindings]{};
    for (uint32_t i = 0; i < composite.count; ++i) {
        const uint32_t slot = composite.bindings[i].slot;
        graphicsBindings[i] = {slot, ToDescriptorType(core::Slot(slot).access), 1,
                               VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    }
    setInfo.bindingCount = composite.count;
    setInfo.pBindings = graphicsBindings;
    r = vkCreateDescriptorSetLayout(info_.device, &setInfo, alloc, &graphicsSetLayout_);
    if (r != VK_SUCCESS) return VkFail("vkCreateDescriptorSetLayout", r);
    layoutInfo.pSetLayouts = &graphicsSetLayout_;
    r = vkCreatePipelineLayout(info_.device, &layoutInfo, alloc, &graphicsPipelineLayout_);
    if (r != VK_SUCCESS) return VkFail("vkCreatePipelineLayout", r);
    return Success();
}

Result ContextImpl::GetShaderModule(const char* name, VkShaderModule* module) {
    for (const CachedModule& m : modules_) {
        if (std::strcmp(m.code->name, name) == 0) {
            *module = m.module;
            return Success();
        }
    }
    const ShaderCode* code = FindShader(name);
    if (code == nullptr)
        return Fail(Status::UnsupportedTextureFormat, "no shader variant %s", name);
    VkShaderModuleCreateInfo moduleInfo{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    moduleInfo.codeSize = code->bytes;
    moduleInfo.pCode = code->words;
    VkResult r = vkCreateShaderModule(info_.device, &moduleInfo, info_.allocationCallbacks, module);
    if (r != VK_SUCCESS) return VkFail("vkCreateShaderModule", r);
    modules_.push_back({code, *module});
    return Success();
}

Result ContextImpl::GetPipeline(const char* variant, const core::SwitchValues& switches,
                                VkPipeline* out) {
    for (const CachedPipeline& cached : pipelines_) {
        if (std::strcmp(cached.variant, variant) == 0 &&
            std::memcmp(cached.switches.values, switches.values, sizeof(switches.values)) == 0) {
            *out = cached.pipeline;
            return Success();
        }
    }
    VkShaderModule module = VK_NULL_HANDLE;
    Result made = GetShaderModule(variant, &module);
    if (!made) return made;
    // Specialisation constant i is switch i (HBAOSwitches.h's constant_id), an int32 each: boolean
    // constants are 32-bit in SPIR-V, so 0 or 1 works for both kinds.
    VkSpecializationMapEntry entries[core::kSwitchCount];
    for (uint32_t i = 0; i < core::kSwitchCount; ++i) {
        entries[i] = {core::Switches()[i].id, static_cast<uint32_t>(i * sizeof(int32_t)),
                      sizeof(int32_t)};
    }
    VkSpecializationInfo specInfo{core::kSwitchCount, entries, sizeof(switches.values),
                                  switches.values};
    VkComputePipelineCreateInfo pipelineInfo{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    pipelineInfo.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    pipelineInfo.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    pipelineInfo.stage.module = module;
    pipelineInfo.stage.pName = "main";
    pipelineInfo.stage.pSpecializationInfo = &specInfo;
    pipelineInfo.layout = pipelineLayout_;
    VkPipeline pipeline = VK_NULL_HANDLE;
    VkResult r = vkCreateComputePipelines(info_.device, info_.pipelineCache, 1, &pipelineInfo,
                                          info_.allocationCallbacks, &pipeline);
    if (r != VK_SUCCESS) return VkFail("vkCreateComputePipelines", r);
    ++statistics_.pipelinesCreated;
    CachedPipeline cached{};
    std::memcpy(cached.variant, variant, sizeof(cached.variant));
    cached.switches = switches;
    cached.pipeline = pipeline;
    pipelines_.push_back(cached);
    *out = pipeline;
    return Success();
}

Result ContextImpl::PreparePipelines(const core::PassPlan& plan, const InputData& input,
                                     const OutputData& output,
                                     VkPipeline (&pipelines)[core::PassPlan::kMaxPasses]) {
    const char* qualifier = OutputQualifier(output.target.format);
    const bool msaaInput = input.depthTexture.info.sampleCount > 1;
    const bool msaaOutput = output.target.info.sampleCount > 1;
    for (uint32_t i = 0; i < plan.count; ++i) {
        const core::PlannedPass& pass = plan.passes[i];
        pipelines[i] = VK_NULL_HANDLE;
        const core::PassShader shader = core::ShaderFor(pass.kind);
        if (shader.name == nullptr) continue;  // the composite: a graphics pipeline of its own
        char variant[core::kVariantNameSize];
        core::ShaderVariantName(shader, qualifier, msaaInput, msaaOutput, variant);
        Result r = GetPipeline(variant, core::PassSwitchValues(plan.features, pass), &pipelines[i]);
        if (!r) return r;
    }
    return Success();
}

}  // namespace hbao::vk

// RenderAO on Vulkan: the core validates the frame and plans it; everything the plan needs is
// made before the first command, so a failure leaves the command buffer as it was; then each
// pass is recorded with the slots of the core's binding table as push descriptors. Per-call
// constants go to this call's slot of the constant ring, so several views per frame and several
// frames in flight never overwrite each other.
#include "Core/FrameConstants.h"
#include "Core/ResultBuilder.h"
#include "HBAOShared.h"
#include "RHI/Vulkan/VulkanContextImpl.h"
#include "RHI/Vulkan/VulkanConversions.h"

namespace hbao::vk {

using core::Fail;
using core::PassKind;
using core::Success;

Result ContextImpl::RenderAO(VkCommandBuffer commandBuffer, const InputData& input,
                             const Parameters& parameters, const OutputData& output) {
    Result r = CheckArguments(commandBuffer, input, output);
    if (!r) return r;
    core::FrameSetup setup;
    r = core::PrepareFrame(ToFrameDesc(input, output, Capabilities()), parameters, &setup);
    if (!r) return r;
    // After the core has checked each info on its own (sizes, sample counts), against the image.
    r = CheckTexturesAgainstInfo(input);
    if (!r) return r;
    const core::PassPlan& plan = setup.plan;

    CallResources call;
    call.setup = &setup;
    call.input = &input;
    call.output = &output;
    if (plan.Contains(PassKind::Composite)) {
        if (output.desc.blendMode != BlendMode::Custom) {
            return Fail(Status::MissingDeviceFeature,
                        "output.target.info.sampleCount = %u needs shaderStorageImageMultisample",
                        output.target.info.sampleCount);
        }
        r = PrepareComposite(output, &call.composite);
        if (!r) return r;
    }
    r = FindOrCreateTargets(core::BuildTargetLayout(plan), plan.tileCount, &call.targets);
    if (!r) return r;
    r = PreparePipelines(plan, input, output, call.pipelines);
    if (!r) return r;

    call.call = statistics_.renderCalls++;
    call.constantsOffset = (call.call % info_.maxCallsInFlight) * constantsStride_;
    coverage_.Begin(call.call, setup, coverageMapped_);
    core::BuildFrameConstants(
        setup, output.desc,
        reinterpret_cast<shader::HBAOFrameConstants*>(constantsMapped_ + call.constantsOffset));
    targets_.CollectRetired(statistics_.renderCalls,
                            [this](TargetSet& set) { DestroyTargets(set); });
    targets_.MarkUsed(call.targets, call.call);

    RecordEntry(commandBuffer, call);
    for (uint32_t i = 0; i < plan.count; ++i)
        RecordPass(commandBuffer, call, i);
    RecordCoverageCopy(commandBuffer, call);
    return Success();
}

Result ContextImpl::CheckArguments(VkCommandBuffer commandBuffer, const InputData& input,
                                   const OutputData& output) const {
    if (commandBuffer == VK_NULL_HANDLE) return Fail(Status::NullArgument, "commandBuffer");
    if (input.depthTexture.view == VK_NULL_HANDLE) {
        return Fail(Status::NullArgument, "input.depthTexture.view is VK_NULL_HANDLE");
    }
    if (output.target.view == VK_NULL_HANDLE) {
        return Fail(Status::NullArgument, "output.target.view is VK_NULL_HANDLE");
    }
    if (input.normals.enable && input.normalTexture.view == VK_NULL_HANDLE) {
        return Fail(Status::NullArgument,
                    "input.normalTexture.view is VK_NULL_HANDLE but "
                    "input.normals.enable is set");
    }
    const Texture* inputs[] = {&input.depthTexture, &input.secondDepthTexture,
                               &input.normalTexture};
    const char* inputNames[] = {"depthTexture", "secondDepthTexture", "normalTexture"};
    for (int i = 0; i < 3; ++i) {
        // Vulkan cannot be asked what an image is, so only handles compare: one image may not be
        // read and written by the same call, whichever subresources the two views take.
        if (inputs[i]->view != VK_NULL_HANDLE &&
            (inputs[i]->view == output.target.view ||
             (inputs[i]->image != VK_NULL_HANDLE && inputs[i]->image == output.target.image))) {
            return Fail(Status::OutputAliasesInput,
                        "output.target is also input.%s (the same VkImage%s): the call would "
                        "write an image it reads",
                        inputNames[i], inputs[i]->view == output.target.view ? "View" : "");
        }
        if (inputs[i]->view != VK_NULL_HANDLE && !IsReadableLayout(inputs[i]->layout)) {
            return Fail(Status::InvalidImageLayout,
                        "input.%s.layout = %d: expected a shader-readable layout "
                        "(SHADER_READ_ONLY_OPTIMAL, DEPTH_(STENCIL_)READ_ONLY_OPTIMAL or GENERAL)",
                        inputNames[i], static_cast<int>(inputs[i]->layout));
        }
    }
    if (output.target.layout != VK_IMAGE_LAYOUT_GENERAL) {
        return Fail(Status::InvalidImageLayout,
                    "output.target.layout = %d: the output is a storage image and must be in "
                    "VK_IMAGE_LAYOUT_GENERAL",
                    static_cast<int>(output.target.layout));
    }
    if (OutputQualifier(output.target.format) == nullptr) {
        return Fail(Status::UnsupportedTextureFormat,
                    "output.target.format = %d: the compute path writes R8G8B8A8_UNORM, "
                    "R16G16B16A16_SFLOAT or R32G32B32A32_SFLOAT",
                    static_cast<int>(output.target.format));
    }
    return Success();
}

// Vulkan has no query for an image's size or sample count, but its memory requirements tell when
// it is smaller than the call says: an image of the declared format, size and samples (a probe,
// sampled only) needs more memory than the image holds. A larger image is never refused (other
// usages, layers or mip levels take more), so only what would be read past its end is caught.
Result ContextImpl::CheckTexturesAgainstInfo(const InputData& input) {
    const Texture* inputs[] = {&input.depthTexture, &input.secondDepthTexture,
                               &input.normalTexture};
    const char* names[] = {"depthTexture", "secondDepthTexture", "normalTexture"};
    const Status sizeStatus[] = {Status::InvalidDepthTextureResolution,
                                 Status::InvalidSecondDepthTextureResolution,
                                 Status::InvalidNormalTextureResolution};
    const Status sampleStatus[] = {Status::InvalidDepthTextureSampleCount,
                                   Status::InvalidSecondDepthTextureSampleCount,
                                   Status::InvalidNormalTextureSampleCount};
    for (int i = 0; i < 3; ++i) {
        const Texture& t = *inputs[i];
        if (t.view == VK_NULL_HANDLE || t.image == VK_NULL_HANDLE) continue;
        if (i == 2 && !input.normals.enable) continue;
        VkMemoryRequirements held{};
        vkGetImageMemoryRequirements(info_.device, t.image, &held);
        VkDeviceSize declared = 0;
        Result r = DeclaredImageBytes(t.format, t.info.width, t.info.height, t.info.sampleCount,
                                      names[i], &declared);
        if (!r) return r;
        if (held.size >= declared) continue;
        VkDeviceSize oneSample = declared;
        if (t.info.sampleCount > 1) {
            r = DeclaredImageBytes(t.format, t.info.width, t.info.height, 1, names[i], &oneSample);
            if (!r) return r;
        }
        const bool sizeWrong = held.size < oneSample;
        return Fail(sizeWrong ? sizeStatus[i] : sampleStatus[i],
                    "input.%s.info says %ux%u with %u sample(s), which needs %llu bytes, but the "
                    "image holds %llu: its %s",
                    names[i], t.info.width, t.info.height, t.info.sampleCount,
                    static_cast<unsigned long long>(declared),
                    static_cast<unsigned long long>(held.size),
                    sizeWrong ? "size is smaller than info says" : "sample count is lower");
    }
    return Success();
}

Result ContextImpl::DeclaredImageBytes(VkFormat format, uint32_t width, uint32_t height,
                                       uint32_t samples, const char* field, VkDeviceSize* bytes) {
    for (const DeclaredImageSize& d : declaredSizes_) {
        if (d.bytes != 0 && d.format == format && d.width == width && d.height == height &&
            d.samples == samples) {
            *bytes = d.bytes;
            return Success();
        }
    }
    VkImageFormatProperties properties{};
    const VkResult supported = vkGetPhysicalDeviceImageFormatProperties(
        info_.physicalDevice, format, VK_IMAGE_TYPE_2D, VK_IMAGE_TILING_OPTIMAL,
        VK_IMAGE_USAGE_SAMPLED_BIT, 0, &properties);
    if (supported != VK_SUCCESS || (properties.sampleCounts & samples) == 0 ||
        properties.maxExtent.width < width || properties.maxExtent.height < height) {
        return Fail(Status::UnsupportedTextureFormat,
                    "input.%s: format %d, %ux%u with %u sample(s), cannot be sampled on this "
                    "device",
                    field, static_cast<int>(format), width, height, samples);
    }
    VkImageCreateInfo probe{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    probe.imageType = VK_IMAGE_TYPE_2D;
    probe.format = format;
    probe.extent = {width, height, 1};
    probe.mipLevels = 1;
    probe.arrayLayers = 1;
    probe.samples = static_cast<VkSampleCountFlagBits>(samples);
    probe.tiling = VK_IMAGE_TILING_OPTIMAL;
    probe.usage = VK_IMAGE_USAGE_SAMPLED_BIT;
    VkImage image = VK_NULL_HANDLE;
    const VkResult made = vkCreateImage(info_.device, &probe, info_.allocationCallbacks, &image);
    if (made != VK_SUCCESS)
        return VkFail("vkCreateImage (the size an input's info declares)", made);
    VkMemoryRequirements needs{};
    vkGetImageMemoryRequirements(info_.device, image, &needs);
    vkDestroyImage(info_.device, image, info_.allocationCallbacks);
    declaredSizes_[nextDeclaredSize_] = {format, width, height, samples, needs.size};
    nextDeclaredSize_ =
        (nextDeclaredSize_ + 1) % (sizeof(declaredSizes_) / sizeof(declaredSizes_[0]));
    *bytes = needs.size;
    return Success();
}

// Entry: the application's writes to the inputs (and output) become visible to compute; new
// targets and the stand-ins move to GENERAL, where they stay; the tile ranges restart.
void ContextImpl::RecordEntry(VkCommandBuffer commandBuffer, const CallResources& call) {
    TargetSet& targets = call.targets->set;
    VkImageMemoryBarrier transitions[core::TargetLayout::kMaxTargets + 1];
    uint32_t transitionCount = 0;
    auto toGeneral = [&](const TargetImage& image) {
        VkImageMemoryBarrier& b = transitions[transitionCount++];
        b = {VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
        b.srcAccessMask = 0;
        b.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
        b.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
        b.newLayout = VK_IMAGE_LAYOUT_GENERAL;
        b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        b.image = image.image;
        b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, image.desc.layers};
    };
    if (!targets.initialised) {
        for (const TargetImage& image : targets.images)
            toGeneral(image);
        targets.initialised = true;
    }
    if (!standInsInitialised_) {
        toGeneral(standIn_);
        standInsInitialised_ = true;
    }
    // Nearest at the largest key, farthest at the smallest. The entry barrier below orders these
    // writes before the first pass.
    if (targets.tiles != VK_NULL_HANDLE) {
        const VkDeviceSize half = VkDeviceSize{targets.tileCount} * sizeof(uint32_t);
        vkCmdFillBuffer(commandBuffer, targets.tiles, 0, half, 0xffffffffu);
        vkCmdFillBuffer(commandBuffer, targets.tiles, half, VK_WHOLE_SIZE, 0u);
    }
    VkMemoryBarrier entry{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    entry.srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
    entry.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
    vkCmdPipelineBarrier(commandBuffer, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                         VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &entry, 0, nullptr,
                         transitionCount, transitions);
    if (queries_ != VK_NULL_HANDLE) {
        const uint32_t first = timestamps_.Begin(call.call);
        vkCmdResetQueryPool(commandBuffer, queries_, first, core::TimestampRing::kStampsPerCall);
        vkCmdWriteTimestamp(commandBuffer, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, queries_, first);
        // lavapipe takes a timestamp at its next flush, and runs a dispatch at once: after a
        // render pass in the same command buffer the start stamp came after the first pass
        // (LinearizeDepth read 0.02 ms in the mini-engine). A barrier is a flush there. A GPU
        // needs none (the entry barrier has drained the queue), and there it is not free: it
        // added 1.2 microseconds to every frame's measured LinearizeDepth on an NVIDIA H200
        // (Tests/Benchmarks/Results/pass_profile.md, eleventh round).
        if (properties_.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU) {
            vkCmdPipelineBarrier(commandBuffer, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                                 VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 0, nullptr, 0, nullptr, 0,
                                 nullptr);
        }
    }
}

// Exit of a counting call: its coverage counters into its slot, which the host reads without a
// fence (core::CoverageRing says how it tells a finished slot).
void ContextImpl::RecordCoverageCopy(VkCommandBuffer commandBuffer, const CallResources& call) {
    uint32_t first = 0;
    if (!coverage_.Find(call.call, &first)) return;
    const TargetSet& targets = call.targets->set;
    VkMemoryBarrier counted{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    counted.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    counted.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    vkCmdPipelineBarrier(commandBuffer, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                         VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1, &counted, 0, nullptr, 0, nullptr);
    VkBufferCopy region{};
    region.srcOffset = VkDeviceSize{2} * targets.tileCount * sizeof(uint32_t);
    region.dstOffset = VkDeviceSize{first} * sizeof(uint32_t);
    region.size = core::CoverageRing::kWords * sizeof(uint32_t);
    vkCmdCopyBuffer(commandBuffer, targets.tiles, coverageReadback_, 1, &region);
    VkMemoryBarrier toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    toHost.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    toHost.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(commandBuffer, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT,
                         0, 1, &toHost, 0, nullptr, 0, nullptr);
}

void ContextImpl::RecordTimestamp(VkCommandBuffer commandBuffer, VkPipelineStageFlagBits stage,
                                  uint64_t call, PassKind kind) {
    if (queries_ == VK_NULL_HANDLE) return;
    vkCmdWriteTimestamp(commandBuffer, stage, queries_, timestamps_.AfterPass(call, kind));
}

// The pass's slots from the core's table, each resolved to a descriptor.
void ContextImpl::PushBindings(VkCommandBuffer commandBuffer, VkPipelineBindPoint bindPoint,
                               VkPipelineLayout layout, const CallResources& call,
                               const core::PlannedPass& pass) {
    const core::PassPlan& plan = call.setup->plan;
    const TargetSet& targets = call.targets->set;
    const core::PassBindingList list = core::ResolveBindings(
        plan, call.targets->layout, pass, call.input->secondDepthTexture.view != VK_NULL_HANDLE);
    VkDescriptorImageInfo images[core::PassBindingList::kMaxBindings] = {};
    VkDescriptorBufferInfo buffers[core::PassBindingList::kMaxBindings] = {};
    VkWriteDescriptorSet writes[core::PassBindingList::kMaxBindings];
    for (uint32_t i = 0; i < list.count; ++i) {
        const core::PassBinding& b = list.bindings[i];
        const core::SlotInfo& slot = core::Slot(b.slot);
        const bool sampled = slot.access == core::SlotAccess::Sampled;
        const VkSampler sampler = sampled ? sampler_ : VK_NULL_HANDLE;
        const auto image = [&](VkImageView view, VkImageLayout imageLayout) {
            images[i] = {sampler, view, sampled ? imageLayout : VK_IMAGE_LAYOUT_GENERAL};
        };
        switch (b.resource) {
            case core::Resource::Constants:
                buffers[i] = {constants_, call.constantsOffset, sizeof(shader::HBAOFrameConstants)};
                break;
            case core::Resource::Tiles:
                buffers[i] = {targets.tiles, 0, VK_WHOLE_SIZE};
                break;
            case core::Resource::InputDepth:
                image(call.input->depthTexture.view, call.input->depthTexture.layout);
                break;
            case core::Resource::InputSecondDepth:
                image(call.input->secondDepthTexture.view, call.input->secondDepthTexture.layout);
                break;
            case core::Resource::InputNormals:
                image(call.input->normalTexture.view, call.input->normalTexture.layout);
                break;
            case core::Resource::Target:
                image(targets.Find(b.target)->view, VK_IMAGE_LAYOUT_GENERAL);
                break;
            case core::Resource::Output:
                image(call.output->target.view, VK_IMAGE_LAYOUT_GENERAL);
                break;
            case core::Resource::StandIn:
                if (slot.access == core::SlotAccess::StorageBuffer) {
                    buffers[i] = {standInBuffer_, 0, VK_WHOLE_SIZE};
                } else {
                    image(
                        slot.shape == core::SlotShape::Array2D ? standInArrayView_ : standIn_.view,
                        VK_IMAGE_LAYOUT_GENERAL);
                }
                break;
        }
        const bool buffer = slot.access == core::SlotAccess::UniformBuffer ||
                            slot.access == core::SlotAccess::StorageBuffer;
        writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                     nullptr,
                     VK_NULL_HANDLE,
                     b.slot,
                     0,
                     1,
                     ToDescriptorType(slot.access),
                     buffer ? nullptr : &images[i],
                     buffer ? &buffers[i] : nullptr,
                     nullptr};
    }
    pushDescriptorSet_(commandBuffer, bindPoint, layout, 0, list.count, writes);
}

void ContextImpl::RecordPass(VkCommandBuffer commandBuffer, const CallResources& call,
                             uint32_t index) {
    const core::PassPlan& plan = call.setup->plan;
    const core::PlannedPass& pass = plan.passes[index];
    if (pass.kind == PassKind::Composite) {
        RecordComposite(commandBuffer, call, pass);
        return;
    }
    vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, call.pipelines[index]);
    PushBindings(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, pipelineLayout_, call, pass);
    vkCmdDispatch(commandBuffer, pass.groups[0], pass.groups[1], pass.groups[2]);
    RecordTimestamp(commandBuffer, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, call.call, pass.kind);
    // Each pass reads what the one before wrote; after the last, whatever the application does
    // with the output sees it.
    const bool last = index + 1 == plan.count;
    VkMemoryBarrier between{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    between.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    between.dstAccessMask = last ? VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT
                                 : VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
    vkCmdPipelineBarrier(
        commandBuffer, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
        last ? VK_PIPELINE_STAGE_ALL_COMMANDS_BIT : VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1,
        &between, 0, nullptr, 0, nullptr);
}

}  // namespace hbao::vk

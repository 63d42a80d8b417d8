// The Vulkan context's lifetime: creation (device checks, the constant ring, timestamps, the
// layouts and stand-ins), the memory it reports, its timings and its release.
#include "RHI/Vulkan/VulkanContext.h"

#include <algorithm>

#include "Core/ContextAllocation.h"
#include "Core/ResultBuilder.h"
#include "HBAOShared.h"
#include "RHI/Vulkan/VulkanContextImpl.h"
#include "RHI/Vulkan/VulkanConversions.h"

namespace hbao::vk {

using core::Fail;
using core::Success;

const TargetImage* TargetSet::Find(core::TargetId id) const {
    for (const TargetImage& image : images)
        if (image.desc.id == id) return &image;
    return nullptr;
}

Result ContextImpl::Init(const ContextCreateInfo& info) {
    info_ = info;
    if (info.instance == VK_NULL_HANDLE || info.physicalDevice == VK_NULL_HANDLE ||
        info.device == VK_NULL_HANDLE) {
        return Fail(Status::NullArgument, "createInfo.%s is VK_NULL_HANDLE",
                    info.instance == VK_NULL_HANDLE         ? "instance"
                    : info.physicalDevice == VK_NULL_HANDLE ? "physicalDevice"
                                                            : "device");
    }
    if (static_cast<uint32_t>(info.blurPasses) > static_cast<uint32_t>(BlurPasses::Fused)) {
        return Fail(Status::ParameterOutOfRange, "createInfo.blurPasses = %u: not a BlurPasses",
                    static_cast<uint32_t>(info.blurPasses));
    }
    if (info.maxCallsInFlight == 0) {
        return Fail(Status::ParameterOutOfRange, "createInfo.maxCallsInFlight is 0");
    }
    // The family is read only for timestamps today, but a wrong one is the application's mistake
    // whatever is enabled: refused here rather than when timestamps are turned on.
    uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(info.physicalDevice, &familyCount, nullptr);
    if (info.queueFamilyIndex >= familyCount) {
        return Fail(Status::ParameterOutOfRange,
                    "createInfo.queueFamilyIndex = %u, but the physical device has %u queue "
                    "famil%s",
                    info.queueFamilyIndex, familyCount, familyCount == 1 ? "y" : "ies");
    }
    vkGetPhysicalDeviceProperties(info.physicalDevice, &properties_);
    vkGetPhysicalDeviceMemoryProperties(info.physicalDevice, &memory_);
    if (VK_API_VERSION_MINOR(properties_.apiVersion) < 1 &&
        VK_API_VERSION_MAJOR(properties_.apiVersion) == 1) {
        return Fail(Status::MissingDeviceFeature, "the device supports Vulkan 1.%u; 1.1 is needed",
                    VK_API_VERSION_MINOR(properties_.apiVersion));
    }
    Result r = core::CheckWorkgroupLimits(properties_.limits.maxComputeWorkGroupInvocations,
                                          properties_.limits.maxComputeWorkGroupSize);
    if (!r) return r;
    VkPhysicalDeviceFeatures features{};
    vkGetPhysicalDeviceFeatures(info.physicalDevice, &features);
    storageImageMultisample_ = features.shaderStorageImageMultisample == VK_TRUE;
    if (!features.shaderStorageImageWriteWithoutFormat) {
        return Fail(Status::MissingDeviceFeature,
                    "shaderStorageImageWriteWithoutFormat is not supported by the device");
    }
    pushDescriptorSet_ = reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(
        vkGetDeviceProcAddr(info.device, "vkCmdPushDescriptorSetKHR"));
    if (pushDescriptorSet_ == nullptr) {
        return Fail(Status::MissingDeviceFeature,
                    "vkCmdPushDescriptorSetKHR not found: enable VK_KHR_push_descriptor on the "
                    "device");
    }
    // Targets of a size no longer kept may still be read by command buffers in flight.
    targets_.Init(info.maxCallsInFlight);
    r = CreateLayouts();
    if (!r) return r;
    r = CreateConstantRing();
    if (!r) return r;
    r = CreateCoverageReadback();
    if (!r) return r;
    if (info.enableTimestamps) {
        r = CreateTimestamps();
        if (!r) return r;
    }
    return CreateStandIns();
}

Result ContextImpl::CreateConstantRing() {
    const VkDeviceSize align =
        std::max<VkDeviceSize>(properties_.limits.minUniformBufferOffsetAlignment, 16);
    constantsStride_ = (sizeof(shader::HBAOFrameConstants) + align - 1) / align * align;
    void* mapped = nullptr;
    Result r = CreateMappedBuffer(constantsStride_ * info_.maxCallsInFlight,
                                  VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, &constants_,
                                  &constantsMemory_, &constantsBytes_, &mapped);
    constantsMapped_ = static_cast<uint8_t*>(mapped);
    return r;
}

// The coverage slots: host-coherent memory the end of a counting call copies its counts into.
Result ContextImpl::CreateCoverageReadback() {
    coverage_.Init(info_.maxCallsInFlight);
    void* mapped = nullptr;
    Result r = CreateMappedBuffer(coverage_.Bytes(), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                  &coverageReadback_, &coverageMemory_, &coverageBytes_, &mapped);
    coverageMapped_ = static_cast<uint32_t*>(mapped);
    return r;
}

Result ContextImpl::CreateMappedBuffer(VkDeviceSize bytes, VkBufferUsageFlags usage,
                                       VkBuffer* buffer, VkDeviceMemory* memory,
                                       VkDeviceSize* allocated, void** mapped) {
    VkBufferCreateInfo bufferInfo{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bufferInfo.size = bytes;
    bufferInfo.usage = usage;
    VkResult r = vkCreateBuffer(info_.device, &bufferInfo, info_.allocationCallbacks, buffer);
    if (r != VK_SUCCESS) return VkFail("vkCreateBuffer", r);
    VkMemoryRequirements requirements;
    vkGetBufferMemoryRequirements(info_.device, *buffer, &requirements);
    VkMemoryAllocateInfo allocInfo{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    allocInfo.allocationSize = requirements.size;
    Result found =
        FindMemoryType(requirements.memoryTypeBits,
                       VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                       &allocInfo.memoryTypeIndex);
    if (!found) return found;
    r = vkAllocateMemory(info_.device, &allocInfo, info_.allocationCallbacks, memory);
    if (r != VK_SUCCESS) return VkFail("vkAllocateMemory", r);
    ++statistics_.memoryAllocations;
    *allocated = requirements.size;
    r = vkBindBufferMemory(info_.device, *buffer, *memory, 0);
    if (r != VK_SUCCESS) return VkFail("vkBindBufferMemory", r);
    r = vkMapMemory(info_.device, *memory, 0, VK_WHOLE_SIZE, 0, mapped);
    if (r != VK_SUCCESS) return VkFail("vkMapMemory", r);
    return Success();
}

Result ContextImpl::CreateTimestamps() {
    uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(info_.physicalDevice, &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(info_.physicalDevice, &familyCount, families.data());
    if (families[info_.queueFamilyIndex].timestampValidBits == 0) {
        return Fail(Status::MissingDeviceFeature,
                    "createInfo.enableTimestamps: queue family %u has no timestamps",
                    info_.queueFamilyIndex);
    }
    const uint32_t bits = families[info_.queueFamilyIndex].timestampValidBits;
    timestampMask_ = bits >= 64 ? ~0ull : (1ull << bits) - 1;
    timestampPeriodNs_ = properties_.limits.timestampPeriod;
    timestamps_.Init(info_.maxCallsInFlight);
    VkQueryPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    poolInfo.queryType = VK_QUERY_TYPE_TIMESTAMP;
    poolInfo.queryCount = timestamps_.QueryCount();
    const VkResult r =
        vkCreateQueryPool(info_.device, &poolInfo, info_.allocationCallbacks, &queries_);
    if (r != VK_SUCCESS) return VkFail("vkCreateQueryPool", r);
    return Success();
}

Result ContextImpl::FindMemoryType(uint32_t bits, VkMemoryPropertyFlags flags,
                                   uint32_t* index) const {
    for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i) {
        if ((bits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & flags) == flags) {
            *index = i;
            return Success();
        }
    }
    return Fail(Status::MemoryAllocationFailed, "no memory type with properties 0x%x for bits 0x%x",
                flags, bits);
}

Result ContextImpl::CreateDeviceBuffer(VkDeviceSize bytes, VkBuffer* buffer, VkDeviceMemory* memory,
                                       VkDeviceSize* allocated) {
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = bytes;
    info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                 VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
    VkResult r = vkCreateBuffer(info_.device, &info, info_.allocationCallbacks, buffer);
    if (r != VK_SUCCESS) return VkFail("vkCreateBuffer", r);
    VkMemoryRequirements requirements;
    vkGetBufferMemoryRequirements(info_.device, *buffer, &requirements);
    VkMemoryAllocateInfo allocInfo{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    allocInfo.allocationSize = requirements.size;
    Result found = FindMemoryType(requirements.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT,
                                  &allocInfo.memoryTypeIndex);
    if (!found) found = FindMemoryType(requirements.memoryTypeBits, 0, &allocInfo.memoryTypeIndex);
    if (!found) return found;
    r = vkAllocateMemory(info_.device, &allocInfo, info_.allocationCallbacks, memory);
    if (r != VK_SUCCESS) return VkFail("vkAllocateMemory", r);
    ++statistics_.memoryAllocations;
    *allocated = requirements.size;
    r = vkBindBufferMemory(info_.device, *buffer, *memory, 0);
    if (r != VK_SUCCESS) return VkFail("vkBindBufferMemory", r);
    return Success();
}

Result ContextImpl::GetCallTimings(uint64_t call, PassTimings* timings) {
    if (timings == nullptr) return Fail(Status::NullArgument, "timings is null");
    *timings = PassTimings{};
    uint32_t first = 0, count = 0;
    if (queries_ == VK_NULL_HANDLE || call >= statistics_.renderCalls ||
        !timestamps_.Find(call, &first, &count)) {
        return Success();
    }
    uint64_t stamps[core::TimestampRing::kStampsPerCall];
    // Without VK_QUERY_RESULT_WAIT_BIT: a call still in flight answers VK_NOT_READY.
    const VkResult r = vkGetQueryPoolResults(info_.device, queries_, first, count, sizeof(stamps),
                                             stamps, sizeof(uint64_t), VK_QUERY_RESULT_64_BIT);
    if (r == VK_NOT_READY) return Success();
    if (r != VK_SUCCESS) return VkFail("vkGetQueryPoolResults", r);
    timestamps_.Convert(call, stamps, timestampPeriodNs_, timestampMask_, timings);
    return Success();
}

Result ContextImpl::GetTimings(PassTimings* timings) {
    return core::NewestReady(
        statistics_.renderCalls, info_.maxCallsInFlight, timings, "timings",
        [this](uint64_t call, PassTimings* t) { return GetCallTimings(call, t); });
}

Result ContextImpl::GetCallCoverage(uint64_t call, CoverageReport* coverage) {
    if (coverage == nullptr) return Fail(Status::NullArgument, "coverage is null");
    *coverage = CoverageReport{};
    if (call < statistics_.renderCalls) coverage_.ReadMapped(call, coverageMapped_, coverage);
    return Success();
}

Result ContextImpl::GetCoverage(CoverageReport* coverage) {
    return core::NewestReady(
        statistics_.renderCalls, info_.maxCallsInFlight, coverage, "coverage",
        [this](uint64_t call, CoverageReport* c) { return GetCallCoverage(call, c); });
}

uint64_t ContextImpl::GetAllocatedGpuMemoryBytes() const {
    uint64_t bytes = constantsBytes_ + coverageBytes_ + standIn_.bytes;
    targets_.ForEachSet([&bytes](const TargetSet& set) {
        bytes += set.tileBytes;
        for (const TargetImage& image : set.images)
            bytes += image.bytes;
    });
    return bytes;
}

void ContextImpl::DestroyAll() {
    const VkDevice device = info_.device;
    if (device == VK_NULL_HANDLE) return;
    const VkAllocationCallbacks* alloc = info_.allocationCallbacks;
    targets_.Clear([this](TargetSet& set) { DestroyTargets(set); });
    vkDestroyBuffer(device, standInBuffer_, alloc);
    vkFreeMemory(device, standInBufferMemory_, alloc);
    vkDestroyImageView(device, standInArrayView_, alloc);
    vkDestroyImageView(device, standIn_.view, alloc);
    vkDestroyImage(device, standIn_.image, alloc);
    vkFreeMemory(device, standIn_.memory, alloc);
    for (const CachedPipeline& p : pipelines_)
        vkDestroyPipeline(device, p.pipeline, alloc);
    for (const CachedModule& m : modules_)
        vkDestroyShaderModule(device, m.module, alloc);
    pipelines_.clear();
    modules_.clear();
    if (constantsMapped_ != nullptr) vkUnmapMemory(device, constantsMemory_);
    vkDestroyBuffer(device, constants_, alloc);
    vkFreeMemory(device, constantsMemory_, alloc);
    if (coverageMapped_ != nullptr) vkUnmapMemory(device, coverageMemory_);
    vkDestroyBuffer(device, coverageReadback_, alloc);
    vkFreeMemory(device, coverageMemory_, alloc);
    for (const CachedBlendPipeline& p : blendPipelines_)
        vkDestroyPipeline(device, p.pipeline, alloc);
    for (const CachedFramebuffer& f : framebuffers_)
        vkDestroyFramebuffer(device, f.framebuffer, alloc);
    for (const CachedRenderPass& p : renderPasses_)
        vkDestroyRenderPass(device, p.pass, alloc);
    vkDestroyPipelineLayout(device, graphicsPipelineLayout_, alloc);
    vkDestroyDescriptorSetLayout(device, graphicsSetLayout_, alloc);
    vkDestroyQueryPool(device, queries_, alloc);
    vkDestroyPipelineLayout(device, pipelineLayout_, alloc);
    vkDestroyDescriptorSetLayout(device, setLayout_, alloc);
    vkDestroySampler(device, sampler_, alloc);
}

void ContextImpl::Release() {
    DestroyAll();
    core::DestroyContextObject(this, info_.heap);
}

const TargetSet* ContextImpl::lastTargets() const {
    const auto* entry = targets_.LastUsed();
    return entry != nullptr ? &entry->set : nullptr;
}

const TargetSet* LastTargetSet(const Context* context) {
    return static_cast<const ContextImpl*>(context)->lastTargets();
}

Result CreateContext(const ContextCreateInfo& createInfo, Context** context) {
    return core::CreateContextObject<ContextImpl>(createInfo, context);
}

}  // namespace hbao::vk

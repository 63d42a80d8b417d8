// The Vulkan context: records the core's pass plan as compute dispatches into the application's
// command buffer. Descriptors are pushed (VK_KHR_push_descriptor), so recording allocates no
// descriptor sets; per-call constants live in a ring of uniform-buffer slots, one per call in
// flight, so several views per frame and several frames in flight never overwrite each other.
#include "RHI/Vulkan/VulkanContext.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <new>

#include "Core/ContextAllocation.h"
#include "Core/FrameConstants.h"
#include "Core/FrameSetup.h"
#include "Core/ResultBuilder.h"
#include "Core/ShaderVariants.h"
#include "Core/Validation.h"
#include "Core/VersionCheck.h"
#include "RHI/Vulkan/VulkanShaders.h"

namespace hbao::vk {
namespace {

using core::Fail;
using core::PassKind;
using core::Success;
using core::TargetId;

constexpr size_t kMaxTargetSets = 4;
constexpr int kSpecCount = core::kSwitchCount;

// Binding numbers of the one push-descriptor set every pass uses (see Shaders/*.comp).
enum Binding : uint32_t {
    kConstants = 0,
    kInputDepth = 1,
    kInputSecondDepth = 2,
    kInputNormals = 3,
    kSampledA = 4,
    kSampledB = 5,
    kStorage = 6,
    kOutput = 7,
    kTiles = 8,
    kSampledC = 9,
    kStorageB = 10,
    kBindingCount = 11,
};

Result VkFail(const char* call, VkResult result) {
    return Fail(Status::VulkanCallFailed, "%s returned VkResult %d", call,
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

// A pipeline is one shader variant with one set of specialisation constants.
struct PipelineKey {
    char shader[48] = {};
    int32_t spec[kSpecCount] = {};
    bool operator==(const PipelineKey& o) const {
        return std::memcmp(shader, o.shader, sizeof(shader)) == 0 &&
               std::memcmp(spec, o.spec, sizeof(spec)) == 0;
    }
};

struct CachedPipeline {
    PipelineKey key;
    VkPipeline pipeline;
};

struct CachedModule {
    const ShaderCode* code;
    VkShaderModule module;
};

struct RetiredSet {
    TargetSet set;
    uint64_t retiredAtCall;
};

}  // namespace

const TargetImage* TargetSet::Find(TargetId id) const {
    for (const TargetImage& image : images)
        if (image.desc.id == id) return &image;
    return nullptr;
}

class ContextImpl final : public Context {
public:
    Result Init(const ContextCreateInfo& info);
    Result RenderAO(VkCommandBuffer commandBuffer, const InputData& input,
                    const Parameters& parameters, const OutputData& output) override;
    Result PreCreateTargets(const Parameters& parameters, uint32_t viewportWidth,
                            uint32_t viewportHeight) override;
    uint64_t GetAllocatedGpuMemoryBytes() const override;
    ContextStatistics GetStatistics() const override { return statistics_; }
    Result GetTimings(PassTimings* timings) override;
    Result GetCallTimings(uint64_t call, PassTimings* timings) override;
    void Release() override;

    const TargetSet* lastTargets() const { return lastTargets_; }

private:
    // tileCount 0: the plan classifies no tiles.
    Result FindOrCreateTargets(const core::TargetLayout& layout, uint32_t tileCount,
                               TargetSet** set);
    Result CreateTarget(const core::InternalTarget& desc, TargetImage* image);
    void DestroyTargets(TargetSet& set);
    void CollectRetired(bool all);
    Result GetPipeline(const char* shader, const int32_t (&spec)[kSpecCount], VkPipeline* out);
    // The module of an embedded shader variant, created on first use.
    Result GetShaderModule(const char* name, VkShaderModule* module);
    Result FindMemoryType(uint32_t bits, VkMemoryPropertyFlags flags, uint32_t* index) const;
    Result CreateDeviceBuffer(VkDeviceSize bytes, VkBuffer* buffer, VkDeviceMemory* memory,
                              VkDeviceSize* allocated);
    void DestroyAll();

    ContextCreateInfo info_{};
    VkPhysicalDeviceProperties properties_{};
    VkPhysicalDeviceMemoryProperties memory_{};
    PFN_vkCmdPushDescriptorSetKHR pushDescriptorSet_ = nullptr;
    bool storageImageMultisample_ = false;
    VkSampler sampler_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout pipelineLayout_ = VK_NULL_HANDLE;
    VkBuffer constants_ = VK_NULL_HANDLE;
    VkDeviceMemory constantsMemory_ = VK_NULL_HANDLE;
    VkDeviceSize constantsStride_ = 0;
    VkDeviceSize constantsBytes_ = 0;
    uint8_t* constantsMapped_ = nullptr;
    // A 1x1 image bound where a shader declares a 2D resource its variant does not touch.
    TargetImage dummy2D_;
    // Bound as the tile buffer where a pass declares it but the plan has none (debug views).
    VkBuffer dummyTiles_ = VK_NULL_HANDLE;
    VkDeviceMemory dummyTilesMemory_ = VK_NULL_HANDLE;
    VkDeviceSize dummyTilesBytes_ = 0;
    bool dummiesInitialised_ = false;
    std::vector<TargetSet> targetSets_;
    std::vector<RetiredSet> retired_;
    std::vector<CachedPipeline> pipelines_;
    std::vector<CachedModule> modules_;
    const TargetSet* lastTargets_ = nullptr;
    ContextStatistics statistics_{};
    // The graphics composite (custom blend states): one render pass per output format and sample
    // count, one framebuffer per output view, one pipeline per blend state.
    Result PrepareComposite(const OutputData& output, VkRenderPass* pass,
                            VkFramebuffer* framebuffer, VkPipeline* pipeline);
    VkDescriptorSetLayout graphicsSetLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout graphicsPipelineLayout_ = VK_NULL_HANDLE;
    struct CachedRenderPass {
        VkFormat format;
        uint32_t samples;
        VkRenderPass pass;
    };
    struct CachedFramebuffer {
        VkImageView view;
        uint32_t width, height;
        VkRenderPass pass;
        VkFramebuffer framebuffer;
    };
    struct CachedBlendPipeline {
        VkRenderPass pass;
        uint32_t samples;
        CustomBlendState blend;
        VkPipeline pipeline;
    };
    std::vector<CachedRenderPass> renderPasses_;
    std::vector<CachedFramebuffer> framebuffers_;
    std::vector<CachedBlendPipeline> blendPipelines_;
    // Timestamps: per ring slot, one before the first pass and one after each.
    VkQueryPool queries_ = VK_NULL_HANDLE;
    double timestampPeriodNs_ = 1.0;
    uint64_t timestampMask_ = ~0ull;
    struct SlotPasses {
        uint64_t call = ~0ull;
        uint32_t count = 0;
        PassKind kinds[core::PassPlan::kMaxPasses];
    };
    std::vector<SlotPasses> slotPasses_;
};

Result ContextImpl::GetCallTimings(uint64_t call, PassTimings* timings) {
    if (timings == nullptr) return Fail(Status::NullArgument, "timings is null");
    *timings = PassTimings{};
    if (queries_ == VK_NULL_HANDLE || call >= statistics_.renderCalls) return Success();
    constexpr uint32_t perSlot = core::PassPlan::kMaxPasses + 1;
    const uint32_t slot = static_cast<uint32_t>(call % info_.maxCallsInFlight);
    const SlotPasses& passes = slotPasses_[slot];
    if (passes.call != call || passes.count == 0) return Success();
    uint64_t stamps[perSlot];
    // Without VK_QUERY_RESULT_WAIT_BIT: a call still in flight answers VK_NOT_READY.
    const VkResult r =
        vkGetQueryPoolResults(info_.device, queries_, slot * perSlot, passes.count + 1,
                              sizeof(stamps), stamps, sizeof(uint64_t), VK_QUERY_RESULT_64_BIT);
    if (r == VK_NOT_READY) return Success();
    if (r != VK_SUCCESS) return VkFail("vkGetQueryPoolResults", r);
    timings->valid = true;
    timings->call = call;
    timings->count = passes.count;
    for (uint32_t i = 0; i < passes.count; ++i) {
        const uint64_t ticks = (stamps[i + 1] - stamps[i]) & timestampMask_;
        timings->passes[i] = {core::PassName(passes.kinds[i]),
                              static_cast<double>(ticks) * timestampPeriodNs_ * 1e-6};
        timings->totalMilliseconds += timings->passes[i].milliseconds;
    }
    return Success();
}

Result ContextImpl::GetTimings(PassTimings* timings) {
    if (timings == nullptr) return Fail(Status::NullArgument, "timings is null");
    *timings = PassTimings{};
    // Newest first.
    for (uint64_t back = 0; back < info_.maxCallsInFlight && back < statistics_.renderCalls;
         ++back) {
        Result r = GetCallTimings(statistics_.renderCalls - 1 - back, timings);
        if (!r || timings->valid) return r;
    }
    return Success();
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
    if (info.maxCallsInFlight == 0) {
        return Fail(Status::ParameterOutOfRange, "createInfo.maxCallsInFlight is 0");
    }
    vkGetPhysicalDeviceProperties(info.physicalDevice, &properties_);
    vkGetPhysicalDeviceMemoryProperties(info.physicalDevice, &memory_);
    if (VK_API_VERSION_MINOR(properties_.apiVersion) < 1 &&
        VK_API_VERSION_MAJOR(properties_.apiVersion) == 1) {
        return Fail(Status::MissingDeviceFeature, "the device supports Vulkan 1.%u; 1.1 is needed",
                    VK_API_VERSION_MINOR(properties_.apiVersion));
    }
    const Result limits =
        core::CheckWorkgroupLimits(properties_.limits.maxComputeWorkGroupInvocations,
                                   properties_.limits.maxComputeWorkGroupSize);
    if (!limits) return limits;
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

    const VkAllocationCallbacks* alloc = info.allocationCallbacks;
    VkSamplerCreateInfo samplerInfo{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    samplerInfo.magFilter = samplerInfo.minFilter = VK_FILTER_NEAREST;
    samplerInfo.addressModeU = samplerInfo.addressModeV = samplerInfo.addressModeW =
        VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    VkResult r = vkCreateSampler(info.device, &samplerInfo, alloc, &sampler_);
    if (r != VK_SUCCESS) return VkFail("vkCreateSampler", r);

    VkDescriptorSetLayoutBinding bindings[kBindingCount]{};
    for (uint32_t b = 0; b < kBindingCount; ++b) {
        bindings[b].binding = b;
        bindings[b].descriptorCount = 1;
        bindings[b].stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
        bindings[b].descriptorType = b == kConstants ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER
                                     : b == kTiles   ? VK_DESCRIPTOR_TYPE_STORAGE_BUFFER
                                     : b == kStorage || b == kOutput || b == kStorageB
                                         ? VK_DESCRIPTOR_TYPE_STORAGE_IMAGE
                                         : VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    }
    VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
    setInfo.bindingCount = kBindingCount;
    setInfo.pBindings = bindings;
    r = vkCreateDescriptorSetLayout(info.device, &setInfo, alloc, &setLayout_);
    if (r != VK_SUCCESS) return VkFail("vkCreateDescriptorSetLayout", r);
    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &setLayout_;
    r = vkCreatePipelineLayout(info.device, &layoutInfo, alloc, &pipelineLayout_);
    if (r != VK_SUCCESS) return VkFail("vkCreatePipelineLayout", r);

    // The composite's fragment stage reads the constants and the final AO.
    VkDescriptorSetLayoutBinding graphicsBindings[2] = {
        {kConstants, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {kSampledA, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
         nullptr}};
    setInfo.bindingCount = 2;
    setInfo.pBindings = graphicsBindings;
    r = vkCreateDescriptorSetLayout(info.device, &setInfo, alloc, &graphicsSetLayout_);
    if (r != VK_SUCCESS) return VkFail("vkCreateDescriptorSetLayout", r);
    layoutInfo.pSetLayouts = &graphicsSetLayout_;
    r = vkCreatePipelineLayout(info.device, &layoutInfo, alloc, &graphicsPipelineLayout_);
    if (r != VK_SUCCESS) return VkFail("vkCreatePipelineLayout", r);

    // The constant ring: one aligned slot per call in flight, persistently mapped.
    const VkDeviceSize align =
        std::max<VkDeviceSize>(properties_.limits.minUniformBufferOffsetAlignment, 16);
    constantsStride_ = (sizeof(shader::HBAOFrameConstants) + align - 1) / align * align;
    VkBufferCreateInfo bufferInfo{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bufferInfo.size = constantsStride_ * info.maxCallsInFlight;
    bufferInfo.usage = VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT;
    r = vkCreateBuffer(info.device, &bufferInfo, alloc, &constants_);
    if (r != VK_SUCCESS) return VkFail("vkCreateBuffer", r);
    VkMemoryRequirements requirements;
    vkGetBufferMemoryRequirements(info.device, constants_, &requirements);
    VkMemoryAllocateInfo allocInfo{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    allocInfo.allocationSize = requirements.size;
    Result found =
        FindMemoryType(requirements.memoryTypeBits,
                       VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                       &allocInfo.memoryTypeIndex);
    if (!found) return found;
    r = vkAllocateMemory(info.device, &allocInfo, alloc, &constantsMemory_);
    if (r != VK_SUCCESS) return VkFail("vkAllocateMemory", r);
    ++statistics_.memoryAllocations;
    constantsBytes_ = requirements.size;
    r = vkBindBufferMemory(info.device, constants_, constantsMemory_, 0);
    if (r != VK_SUCCESS) return VkFail("vkBindBufferMemory", r);
    void* mapped = nullptr;
    r = vkMapMemory(info.device, constantsMemory_, 0, VK_WHOLE_SIZE, 0, &mapped);
    if (r != VK_SUCCESS) return VkFail("vkMapMemory", r);
    constantsMapped_ = static_cast<uint8_t*>(mapped);

    if (info.enableTimestamps) {
        uint32_t familyCount = 0;
        vkGetPhysicalDeviceQueueFamilyProperties(info.physicalDevice, &familyCount, nullptr);
        std::vector<VkQueueFamilyProperties> families(familyCount);
        vkGetPhysicalDeviceQueueFamilyProperties(info.physicalDevice, &familyCount,
                                                 families.data());
        if (info.queueFamilyIndex >= familyCount ||
            families[info.queueFamilyIndex].timestampValidBits == 0) {
            return Fail(Status::MissingDeviceFeature,
                        "createInfo.enableTimestamps: queue family %u has no timestamps",
                        info.queueFamilyIndex);
        }
        const uint32_t bits = families[info.queueFamilyIndex].timestampValidBits;
        timestampMask_ = bits >= 64 ? ~0ull : (1ull << bits) - 1;
        timestampPeriodNs_ = properties_.limits.timestampPeriod;
        VkQueryPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
        poolInfo.queryType = VK_QUERY_TYPE_TIMESTAMP;
        poolInfo.queryCount = info.maxCallsInFlight * (core::PassPlan::kMaxPasses + 1);
        r = vkCreateQueryPool(info.device, &poolInfo, alloc, &queries_);
        if (r != VK_SUCCESS) return VkFail("vkCreateQueryPool", r);
        slotPasses_.resize(info.maxCallsInFlight);
    }
    Result made = CreateDeviceBuffer(16, &dummyTiles_, &dummyTilesMemory_, &dummyTilesBytes_);
    if (!made) return made;
    return CreateTarget({TargetId::Normals, core::TargetFormat::RGBA16F, 1, 1, 1}, &dummy2D_);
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
    const bool array = desc.id == TargetId::ViewDepth || desc.id == TargetId::SliceDepth ||
                       desc.id == TargetId::SliceAO;
    VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    viewInfo.image = image->image;
    viewInfo.viewType = array ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D;
    viewInfo.format = imageInfo.format;
    viewInfo.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, array ? desc.layers : 1};
    r = vkCreateImageView(info_.device, &viewInfo, alloc, &image->view);
    if (r != VK_SUCCESS) return VkFail("vkCreateImageView", r);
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

// Targets of a size no longer used may still be read by command buffers in flight: they are
// destroyed only after maxCallsInFlight more calls.
void ContextImpl::CollectRetired(bool all) {
    for (size_t i = 0; i < retired_.size();) {
        if (all || statistics_.renderCalls - retired_[i].retiredAtCall >= info_.maxCallsInFlight) {
            DestroyTargets(retired_[i].set);
            retired_.erase(retired_.begin() + static_cast<std::ptrdiff_t>(i));
        } else {
            ++i;
        }
    }
}

Result ContextImpl::FindOrCreateTargets(const core::TargetLayout& layout, uint32_t tileCount,
                                        TargetSet** out) {
    for (TargetSet& set : targetSets_) {
        if (core::SameTargets(set.layout, layout) && set.tileCount == tileCount) {
            *out = &set;
            return Success();
        }
    }
    if (targetSets_.size() >= kMaxTargetSets) {
        auto oldest = std::min_element(
            targetSets_.begin(), targetSets_.end(),
            [](const TargetSet& a, const TargetSet& b) { return a.lastUsedCall < b.lastUsedCall; });
        retired_.push_back(RetiredSet{std::move(*oldest), statistics_.renderCalls});
        targetSets_.erase(oldest);
    }
    TargetSet set;
    set.layout = layout;
    set.tileCount = tileCount;
    if (tileCount > 0) {
        Result r = CreateDeviceBuffer(VkDeviceSize{tileCount} * 2 * sizeof(uint32_t), &set.tiles,
                                      &set.tilesMemory, &set.tileBytes);
        if (!r) {
            DestroyTargets(set);
            return r;
        }
    }
    for (uint32_t i = 0; i < layout.count; ++i) {
        TargetImage image;
        Result r = CreateTarget(layout.targets[i], &image);
        set.images.push_back(image);
        if (!r) {
            DestroyTargets(set);
            return r;
        }
    }
    targetSets_.push_back(std::move(set));
    lastTargets_ = nullptr;  // the vector may have moved
    *out = &targetSets_.back();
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

Result ContextImpl::GetPipeline(const char* shader, const int32_t (&spec)[kSpecCount],
                                VkPipeline* out) {
    PipelineKey key;
    std::snprintf(key.shader, sizeof(key.shader), "%s", shader);
    std::memcpy(key.spec, spec, sizeof(spec));
    for (const CachedPipeline& cached : pipelines_) {
        if (cached.key == key) {
            *out = cached.pipeline;
            return Success();
        }
    }
    VkShaderModule module = VK_NULL_HANDLE;
    Result made = GetShaderModule(key.shader, &module);
    if (!made) return made;
    VkSpecializationMapEntry entries[kSpecCount];
    for (int i = 0; i < kSpecCount; ++i)
        entries[i] = {static_cast<uint32_t>(i), static_cast<uint32_t>(i * sizeof(int32_t)),
                      sizeof(int32_t)};
    // Boolean specialisation constants are 32-bit in SPIR-V: 0 or 1 works for both kinds.
    VkSpecializationInfo specInfo{kSpecCount, entries, sizeof(key.spec), key.spec};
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
    pipelines_.push_back({key, pipeline});
    *out = pipeline;
    return Success();
}

namespace {

core::FrameDesc ToFrameDesc(const InputData& input, const OutputData& output) {
    core::FrameDesc frame;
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

}  // namespace

namespace {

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

}  // namespace

Result ContextImpl::PrepareComposite(const OutputData& output, VkRenderPass* pass,
                                     VkFramebuffer* framebuffer, VkPipeline* pipeline) {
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
    info.renderPass = *pass;
    VkResult r =
        vkCreateGraphicsPipelines(info_.device, info_.pipelineCache, 1, &info, alloc, pipeline);
    if (r != VK_SUCCESS) return VkFail("vkCreateGraphicsPipelines", r);
    ++statistics_.pipelinesCreated;
    blendPipelines_.push_back({*pass, samples, blend, *pipeline});
    return Success();
}

Result ContextImpl::RenderAO(VkCommandBuffer commandBuffer, const InputData& input,
                             const Parameters& parameters, const OutputData& output) {
    // Everything is checked and created before the first command is recorded, so a failure
    // leaves the command buffer as it was.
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
    const char* qualifier = OutputQualifier(output.target.format);
    if (qualifier == nullptr) {
        return Fail(Status::UnsupportedTextureFormat,
                    "output.target.format = %d: the compute path writes R8G8B8A8_UNORM, "
                    "R16G16B16A16_SFLOAT or R32G32B32A32_SFLOAT",
                    static_cast<int>(output.target.format));
    }
    core::FrameDesc frame = ToFrameDesc(input, output);
    frame.computeWritesMultisampledOutput = storageImageMultisample_;
    core::FrameSetup setup;
    Result result = core::PrepareFrame(frame, parameters, &setup);
    if (!result) return result;
    const core::PassPlan& plan = setup.plan;
    VkRenderPass compositePass = VK_NULL_HANDLE;
    VkFramebuffer compositeFramebuffer = VK_NULL_HANDLE;
    VkPipeline compositePipeline = VK_NULL_HANDLE;
    if (plan.Contains(PassKind::Composite)) {
        if (output.desc.blendMode != BlendMode::Custom) {
            return Fail(Status::MissingDeviceFeature,
                        "output.target.info.sampleCount = %u needs shaderStorageImageMultisample",
                        output.target.info.sampleCount);
        }
        result =
            PrepareComposite(output, &compositePass, &compositeFramebuffer, &compositePipeline);
        if (!result) return result;
    }

    const core::TargetLayout layout = core::BuildTargetLayout(plan);
    const bool classifyTiles = plan.Contains(PassKind::CoarseAO);
    const uint32_t tileCount = classifyTiles
                                   ? ((setup.width + HBAO_TILE_SIZE - 1) / HBAO_TILE_SIZE) *
                                         ((setup.height + HBAO_TILE_SIZE - 1) / HBAO_TILE_SIZE)
                                   : 0;
    TargetSet* targets = nullptr;
    result = FindOrCreateTargets(layout, tileCount, &targets);
    if (!result) return result;

    // Pipelines for every pass, before recording.
    const bool msaaInput = input.depthTexture.info.sampleCount > 1;
    const bool msaaOutput = output.target.info.sampleCount > 1;
    int32_t spec[kSpecCount];
    core::FillSwitchValues(plan.features, spec);
    VkPipeline pipelines[core::PassPlan::kMaxPasses] = {};
    for (uint32_t i = 0; i < plan.count; ++i) {
        const core::PlannedPass& pass = plan.passes[i];
        const core::PassShader shader = core::ShaderFor(pass.kind);
        if (shader.name == nullptr) continue;
        char name[48];
        std::snprintf(name, sizeof(name), "%s%s%s%s%s", shader.name,
                      shader.outputVariant ? "_" : "", shader.outputVariant ? qualifier : "",
                      shader.inputVariant && msaaInput ? "_msin" : "",
                      shader.outputVariant && msaaOutput ? "_msout" : "");
        int32_t passSpec[kSpecCount];
        std::memcpy(passSpec, spec, sizeof(spec));
        core::SetPassSwitches(pass, passSpec);
        result = GetPipeline(name, passSpec, &pipelines[i]);
        if (!result) return result;
    }

    // Constants into this call's ring slot.
    const uint64_t call = statistics_.renderCalls++;
    const VkDeviceSize slot = (call % info_.maxCallsInFlight) * constantsStride_;
    core::BuildFrameConstants(
        setup, output.desc, reinterpret_cast<shader::HBAOFrameConstants*>(constantsMapped_ + slot));
    CollectRetired(false);
    targets->lastUsedCall = call;
    lastTargets_ = targets;

    // Entry: the application's writes to the inputs (and output) become visible to compute; new
    // targets and the dummies move to GENERAL, where they stay.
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
    if (!targets->initialised) {
        for (const TargetImage& image : targets->images)
            toGeneral(image);
        targets->initialised = true;
    }
    if (!dummiesInitialised_) {
        toGeneral(dummy2D_);
        dummiesInitialised_ = true;
    }
    // Tile ranges restart each call: nearest at the largest key, farthest at the smallest. The
    // entry barrier below orders these writes before the first pass.
    if (targets->tiles != VK_NULL_HANDLE) {
        const VkDeviceSize half = VkDeviceSize{targets->tileCount} * sizeof(uint32_t);
        vkCmdFillBuffer(commandBuffer, targets->tiles, 0, half, 0xffffffffu);
        vkCmdFillBuffer(commandBuffer, targets->tiles, half, half, 0u);
    }
    VkMemoryBarrier entry{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    entry.srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
    entry.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
    vkCmdPipelineBarrier(commandBuffer, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                         VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &entry, 0, nullptr,
                         transitionCount, transitions);
    constexpr uint32_t perSlot = core::PassPlan::kMaxPasses + 1;
    const uint32_t querySlot = static_cast<uint32_t>(call % info_.maxCallsInFlight);
    const uint32_t firstQuery = querySlot * perSlot;
    uint32_t timedPasses = 0;
    if (queries_ != VK_NULL_HANDLE) {
        vkCmdResetQueryPool(commandBuffer, queries_, firstQuery, perSlot);
        vkCmdWriteTimestamp(commandBuffer, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, queries_,
                            firstQuery);
        // lavapipe takes a timestamp at its next flush, and runs a dispatch at once: after a
        // render pass in the same command buffer the start stamp came after the first pass
        // (LinearizeDepth read 0.02 ms in the mini-engine). A barrier is a flush there; on a GPU
        // it waits for nothing, the entry barrier having drained the queue.
        vkCmdPipelineBarrier(commandBuffer, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                             VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 0, nullptr, 0, nullptr, 0,
                             nullptr);
        slotPasses_[querySlot].call = call;
        slotPasses_[querySlot].count = 0;
    }

    const auto sampled = [this](VkImageView view, VkImageLayout imageLayout) {
        return VkDescriptorImageInfo{sampler_, view, imageLayout};
    };
    const VkDescriptorImageInfo dummy2D = sampled(dummy2D_.view, VK_IMAGE_LAYOUT_GENERAL);
    const VkDescriptorImageInfo depthInput =
        sampled(input.depthTexture.view, input.depthTexture.layout);
    const VkDescriptorImageInfo secondInput =
        input.secondDepthTexture.view != VK_NULL_HANDLE && plan.features.dualLayer
            ? sampled(input.secondDepthTexture.view, input.secondDepthTexture.layout)
            : depthInput;
    // An unread normal input still needs a descriptor of the shader's sampler type: the depth
    // input has it.
    const VkDescriptorImageInfo normalInput =
        input.normals.enable ? sampled(input.normalTexture.view, input.normalTexture.layout)
                             : depthInput;
    const VkDescriptorImageInfo outputImage{VK_NULL_HANDLE, output.target.view,
                                            VK_IMAGE_LAYOUT_GENERAL};
    const VkDescriptorBufferInfo constantsInfo{constants_, slot,
                                               sizeof(shader::HBAOFrameConstants)};
    const VkDescriptorBufferInfo tilesInfo =
        targets->tiles != VK_NULL_HANDLE ? VkDescriptorBufferInfo{targets->tiles, 0, VK_WHOLE_SIZE}
                                         : VkDescriptorBufferInfo{dummyTiles_, 0, VK_WHOLE_SIZE};
    const auto view = [&](TargetId id) {
        const TargetImage* t = targets->Find(id);
        return t ? t->view : VK_NULL_HANDLE;
    };

    for (uint32_t i = 0; i < plan.count; ++i) {
        const core::PlannedPass& pass = plan.passes[i];
        if (pass.kind == PassKind::Composite) {
            // Compute results to the fragment shader; then the output as a blended attachment.
            VkMemoryBarrier toGraphics{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
            toGraphics.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
            toGraphics.dstAccessMask = VK_ACCESS_SHADER_READ_BIT |
                                       VK_ACCESS_COLOR_ATTACHMENT_READ_BIT |
                                       VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
            vkCmdPipelineBarrier(commandBuffer, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                                 VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT |
                                     VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                                 0, 1, &toGraphics, 0, nullptr, 0, nullptr);
            const TargetImage* finalAO = targets->Find(TargetId::FinalAO);
            if (finalAO == nullptr) finalAO = targets->Find(TargetId::AO);
            VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
            begin.renderPass = compositePass;
            begin.framebuffer = compositeFramebuffer;
            begin.renderArea = {
                {static_cast<int32_t>(setup.viewportX), static_cast<int32_t>(setup.viewportY)},
                {setup.width, setup.height}};
            vkCmdBeginRenderPass(commandBuffer, &begin, VK_SUBPASS_CONTENTS_INLINE);
            vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, compositePipeline);
            const VkViewport vp{static_cast<float>(setup.viewportX),
                                static_cast<float>(setup.viewportY),
                                static_cast<float>(setup.width),
                                static_cast<float>(setup.height),
                                0.0f,
                                1.0f};
            vkCmdSetViewport(commandBuffer, 0, 1, &vp);
            vkCmdSetScissor(commandBuffer, 0, 1, &begin.renderArea);
            const VkDescriptorImageInfo aoInfo = sampled(finalAO->view, VK_IMAGE_LAYOUT_GENERAL);
            const VkWriteDescriptorSet writes[2] = {
                {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, VK_NULL_HANDLE, kConstants, 0, 1,
                 VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, nullptr, &constantsInfo, nullptr},
                {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, VK_NULL_HANDLE, kSampledA, 0, 1,
                 VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &aoInfo, nullptr, nullptr}};
            pushDescriptorSet_(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS,
                               graphicsPipelineLayout_, 0, 2, writes);
            vkCmdDraw(commandBuffer, 3, 1, 0, 0);
            vkCmdEndRenderPass(commandBuffer);
            if (queries_ != VK_NULL_HANDLE) {
                vkCmdWriteTimestamp(commandBuffer, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                                    queries_, firstQuery + 1 + timedPasses);
                slotPasses_[querySlot].kinds[timedPasses++] = pass.kind;
                slotPasses_[querySlot].count = timedPasses;
            }
            VkMemoryBarrier exit{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
            exit.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
            exit.dstAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
            vkCmdPipelineBarrier(commandBuffer, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                                 VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 1, &exit, 0, nullptr, 0,
                                 nullptr);
            continue;
        }
        if (pipelines[i] == VK_NULL_HANDLE) continue;
        VkDescriptorImageInfo images[kBindingCount] = {};
        bool used[kBindingCount] = {};
        auto bind = [&](Binding b, VkDescriptorImageInfo info) {
            images[b] = info;
            used[b] = true;
        };
        const VkDescriptorImageInfo viewDepth =
            sampled(view(TargetId::ViewDepth), VK_IMAGE_LAYOUT_GENERAL);
        // A pass that writes the output still declares its 2D storage target: the dummy.
        const auto storage = [&](TargetId id) {
            const VkImageView v = view(id);
            return VkDescriptorImageInfo{VK_NULL_HANDLE, v != VK_NULL_HANDLE ? v : dummy2D_.view,
                                         VK_IMAGE_LAYOUT_GENERAL};
        };
        const VkImageView normalsView = view(TargetId::Normals);
        const VkDescriptorImageInfo normals =
            normalsView != VK_NULL_HANDLE ? sampled(normalsView, VK_IMAGE_LAYOUT_GENERAL) : dummy2D;
        switch (pass.kind) {
            case PassKind::LinearizeDepth: {
                bind(kInputDepth, depthInput);
                bind(kInputSecondDepth, secondInput);
                bind(kStorage, storage(TargetId::ViewDepth));
                // Debug views write no slices; the binding then gets the view depths (an array).
                const bool slices = view(TargetId::SliceDepth) != VK_NULL_HANDLE;
                bind(kStorageB, storage(slices ? TargetId::SliceDepth : TargetId::ViewDepth));
                break;
            }
            case PassKind::ReconstructNormals:
                bind(kSampledA, viewDepth);
                bind(kStorage, storage(TargetId::Normals));
                break;
            case PassKind::CoarseAO:
                bind(kInputNormals, normalInput);
                bind(kSampledA, sampled(view(TargetId::SliceDepth), VK_IMAGE_LAYOUT_GENERAL));
                bind(kSampledB, viewDepth);  // normals are rebuilt from it
                bind(kStorage, storage(TargetId::SliceAO));
                break;
            case PassKind::ReinterleaveAO:
                bind(kSampledA, sampled(view(TargetId::SliceAO), VK_IMAGE_LAYOUT_GENERAL));
                bind(kStorage, storage(TargetId::AO));
                bind(kOutput, outputImage);
                break;
            case PassKind::BlurX:
            case PassKind::BlurY: {
                // BlurX reads the slices (binding 9), BlurY BlurX's result (binding 4); each
                // declares both, so the other gets a stand-in of the right type.
                const VkImageView blurred = view(TargetId::BlurredX);
                bind(kSampledA, pass.kind == PassKind::BlurY
                                    ? sampled(blurred, VK_IMAGE_LAYOUT_GENERAL)
                                    : dummy2D);
                bind(kSampledC, sampled(view(TargetId::SliceAO), VK_IMAGE_LAYOUT_GENERAL));
                bind(kSampledB, viewDepth);
                const TargetId destination =
                    pass.kind == PassKind::BlurX ? TargetId::BlurredX : TargetId::FinalAO;
                bind(kStorage, storage(destination));
                bind(kOutput, outputImage);
                break;
            }
            case PassKind::DebugNormals:
                bind(kInputNormals, normalInput);
                bind(kSampledB, normals);
                bind(kOutput, outputImage);
                break;
            case PassKind::DeinterleaveDepth:  // never planned: LinearizeDepth writes the slices
            case PassKind::Composite:
                break;
        }
        const bool tilesUsed = pass.kind == PassKind::LinearizeDepth ||
                               pass.kind == PassKind::CoarseAO || pass.kind == PassKind::BlurX ||
                               pass.kind == PassKind::BlurY;
        VkWriteDescriptorSet writes[kBindingCount];
        uint32_t writeCount = 0;
        if (tilesUsed) {
            writes[writeCount++] = {
                VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, VK_NULL_HANDLE, kTiles, 0, 1,
                VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,      nullptr, &tilesInfo,     nullptr};
        }
        writes[writeCount++] = {
            VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, VK_NULL_HANDLE, kConstants, 0, 1,
            VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,      nullptr, &constantsInfo, nullptr};
        for (uint32_t b = 1; b < kBindingCount; ++b) {
            if (!used[b] || b == kTiles) continue;
            writes[writeCount++] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                    nullptr,
                                    VK_NULL_HANDLE,
                                    b,
                                    0,
                                    1,
                                    b == kStorage || b == kOutput || b == kStorageB
                                        ? VK_DESCRIPTOR_TYPE_STORAGE_IMAGE
                                        : VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                    &images[b],
                                    nullptr,
                                    nullptr};
        }
        vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, pipelines[i]);
        pushDescriptorSet_(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, pipelineLayout_, 0,
                           writeCount, writes);
        vkCmdDispatch(commandBuffer, pass.groups[0], pass.groups[1], pass.groups[2]);
        if (queries_ != VK_NULL_HANDLE) {
            vkCmdWriteTimestamp(commandBuffer, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, queries_,
                                firstQuery + 1 + timedPasses);
            slotPasses_[querySlot].kinds[timedPasses++] = pass.kind;
            slotPasses_[querySlot].count = timedPasses;
        }
        // Each pass reads what the one before wrote.
        VkMemoryBarrier between{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
        between.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
        between.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
        const bool last = i + 1 == plan.count;
        if (last) between.dstAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
        vkCmdPipelineBarrier(
            commandBuffer, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
            last ? VK_PIPELINE_STAGE_ALL_COMMANDS_BIT : VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1,
            &between, 0, nullptr, 0, nullptr);
    }
    return Success();
}

Result ContextImpl::PreCreateTargets(const Parameters& parameters, uint32_t viewportWidth,
                                     uint32_t viewportHeight) {
    Result r = ValidateParameters(parameters);
    if (!r) return r;
    if (viewportWidth == 0 || viewportHeight == 0) {
        return Fail(Status::InvalidViewportDimensions, "viewport %ux%u", viewportWidth,
                    viewportHeight);
    }
    core::FeatureSwitches f;
    f.dualLayer = parameters.enableDualLayerAO;
    f.fp16Depth = parameters.depthStorage == DepthStorage::FP16;
    f.blurRadius = parameters.blur.enable ? static_cast<uint32_t>(parameters.blur.radius) : 0;
    f.stepCount = static_cast<uint32_t>(parameters.stepCount);
    TargetSet* set = nullptr;
    const uint32_t tileCount = ((viewportWidth + HBAO_TILE_SIZE - 1) / HBAO_TILE_SIZE) *
                               ((viewportHeight + HBAO_TILE_SIZE - 1) / HBAO_TILE_SIZE);
    return FindOrCreateTargets(
        core::BuildTargetLayout(core::BuildPassPlan(f, viewportWidth, viewportHeight)), tileCount,
        &set);
}

uint64_t ContextImpl::GetAllocatedGpuMemoryBytes() const {
    uint64_t bytes = constantsBytes_ + dummy2D_.bytes;
    for (const TargetSet& set : targetSets_)
        for (const TargetImage& image : set.images)
            bytes += image.bytes;
    for (const RetiredSet& retired : retired_)
        for (const TargetImage& image : retired.set.images)
            bytes += image.bytes;
    return bytes;
}

void ContextImpl::DestroyAll() {
    const VkDevice device = info_.device;
    if (device == VK_NULL_HANDLE) return;
    const VkAllocationCallbacks* alloc = info_.allocationCallbacks;
    for (TargetSet& set : targetSets_)
        DestroyTargets(set);
    targetSets_.clear();
    CollectRetired(true);
    vkDestroyBuffer(device, dummyTiles_, alloc);
    vkFreeMemory(device, dummyTilesMemory_, alloc);
    vkDestroyImageView(device, dummy2D_.view, alloc);
    vkDestroyImage(device, dummy2D_.image, alloc);
    vkFreeMemory(device, dummy2D_.memory, alloc);
    for (const CachedPipeline& p : pipelines_)
        vkDestroyPipeline(device, p.pipeline, alloc);
    for (const CachedModule& m : modules_)
        vkDestroyShaderModule(device, m.module, alloc);
    pipelines_.clear();
    modules_.clear();
    if (constantsMapped_ != nullptr) vkUnmapMemory(device, constantsMemory_);
    vkDestroyBuffer(device, constants_, alloc);
    vkFreeMemory(device, constantsMemory_, alloc);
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

const TargetSet* LastTargetSet(const Context* context) {
    return static_cast<const ContextImpl*>(context)->lastTargets();
}

Result CreateContext(const ContextCreateInfo& createInfo, Context** context) {
    return core::CreateContextObject<ContextImpl>(createInfo, context);
}

}  // namespace hbao::vk

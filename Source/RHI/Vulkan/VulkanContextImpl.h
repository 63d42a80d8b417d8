// The Vulkan context: the core's pass plan recorded as compute dispatches into the application's
// command buffer. The class is declared here and defined by concern: VulkanContext.cpp (lifetime,
// memory, timings), VulkanTargets.cpp, VulkanPipelines.cpp, VulkanRecording.cpp and
// VulkanComposite.cpp.
#pragma once

#include <hbao/Vulkan.h>

#include <vector>

#include "Core/CoverageRing.h"
#include "Core/FrameSetup.h"
#include "Core/NewestReady.h"
#include "Core/PassBindings.h"
#include "Core/ShaderVariants.h"
#include "Core/TargetCache.h"
#include "Core/TimestampRing.h"
#include "RHI/Vulkan/VulkanContext.h"
#include "RHI/Vulkan/VulkanShaders.h"

namespace hbao::vk {

class ContextImpl final : public Context {
public:
    Result Init(const ContextCreateInfo& info);
    Result RenderAO(VkCommandBuffer commandBuffer, const InputData& input,
                    const Parameters& parameters, const OutputData& output) override;
    using Context::PreCreateTargets;
    Result PreCreateTargets(const Parameters& parameters, const PreCreateDesc& views) override;
    uint64_t GetAllocatedGpuMemoryBytes() const override;
    ContextStatistics GetStatistics() const override { return statistics_; }
    Result GetTimings(PassTimings* timings) override;
    Result GetCallTimings(uint64_t call, PassTimings* timings) override;
    Result GetCoverage(CoverageReport* coverage) override;
    Result GetCallCoverage(uint64_t call, CoverageReport* coverage) override;
    void Release() override;

    const TargetSet* lastTargets() const;

private:
    using Targets = core::TargetCache<TargetSet>::Entry;
    // The graphics composite's objects for one call's output.
    struct CompositeObjects {
        VkRenderPass pass = VK_NULL_HANDLE;
        VkFramebuffer framebuffer = VK_NULL_HANDLE;
        VkPipeline pipeline = VK_NULL_HANDLE;
    };
    // What one call records with, all made before its first command.
    struct CallResources {
        const core::FrameSetup* setup = nullptr;
        const InputData* input = nullptr;
        const OutputData* output = nullptr;
        Targets* targets = nullptr;
        VkPipeline pipelines[core::PassPlan::kMaxPasses] = {};
        CompositeObjects composite;
        VkDeviceSize constantsOffset = 0;
        uint64_t call = 0;
    };

    // VulkanContext.cpp
    Result FindMemoryType(uint32_t bits, VkMemoryPropertyFlags flags, uint32_t* index) const;
    Result CreateDeviceBuffer(VkDeviceSize bytes, VkBuffer* buffer, VkDeviceMemory* memory,
                              VkDeviceSize* allocated);
    Result CreateMappedBuffer(VkDeviceSize bytes, VkBufferUsageFlags usage, VkBuffer* buffer,
                              VkDeviceMemory* memory, VkDeviceSize* allocated, void** mapped);
    Result CreateConstantRing();
    Result CreateCoverageReadback();
    Result CreateTimestamps();
    void DestroyAll();

    // VulkanTargets.cpp
    Result CreateTarget(const core::InternalTarget& desc, TargetImage* image);
    Result CreateTargetSet(const core::TargetLayout& layout, uint32_t tileCount, TargetSet* set);
    void DestroyTargets(TargetSet& set);
    uint64_t LargestTargetHeapBytes() const;
    Result FindOrCreateTargets(const core::TargetLayout& layout, uint32_t tileCount,
                               Targets** targets);
    Result CreateStandIns();
    core::FrameDesc Capabilities() const;

    // VulkanPipelines.cpp
    Result CreateLayouts();
    Result GetShaderModule(const char* name, VkShaderModule* module);
    Result GetPipeline(const char* variant, const core::SwitchValues& switches, VkPipeline* out);
    Result PreparePipelines(const core::PassPlan& plan, const InputData& input,
                            const OutputData& output,
                            VkPipeline (&pipelines)[core::PassPlan::kMaxPasses]);

    // VulkanRecording.cpp
    Result CheckTexturesAgainstInfo(const InputData& input);
    Result DeclaredImageBytes(VkFormat format, uint32_t width, uint32_t height, uint32_t samples,
                              const char* field, VkDeviceSize* bytes);
    Result CheckArguments(VkCommandBuffer commandBuffer, const InputData& input,
                          const OutputData& output) const;
    void RecordEntry(VkCommandBuffer commandBuffer, const CallResources& call);
    void RecordPass(VkCommandBuffer commandBuffer, const CallResources& call, uint32_t index);
    void PushBindings(VkCommandBuffer commandBuffer, VkPipelineBindPoint bindPoint,
                      VkPipelineLayout layout, const CallResources& call,
                      const core::PlannedPass& pass);
    void RecordCoverageCopy(VkCommandBuffer commandBuffer, const CallResources& call);
    void RecordTimestamp(VkCommandBuffer commandBuffer, VkPipelineStageFlagBits stage,
                         uint64_t call, core::PassKind kind);

    // VulkanComposite.cpp
    Result PrepareComposite(const OutputData& output, CompositeObjects* objects);
    Result CreateCompositePipeline(VkRenderPass pass, uint32_t samples,
                                   const CustomBlendState& blend, VkPipeline* pipeline);
    void RecordComposite(VkCommandBuffer commandBuffer, const CallResources& call,
                         const core::PlannedPass& pass);

    ContextCreateInfo info_{};
    VkPhysicalDeviceProperties properties_{};
    VkPhysicalDeviceMemoryProperties memory_{};
    PFN_vkCmdPushDescriptorSetKHR pushDescriptorSet_ = nullptr;
    bool storageImageMultisample_ = false;
    ContextStatistics statistics_{};
    // The memory an image of a texture's declared format, size and samples needs (a probe image
    // made once per description and destroyed), for CheckTexturesAgainstInfo; replaced in turn.
    struct DeclaredImageSize {
        VkFormat format = VK_FORMAT_UNDEFINED;
        uint32_t width = 0, height = 0, samples = 0;
        VkDeviceSize bytes = 0;
    };
    DeclaredImageSize declaredSizes_[8] = {};
    uint32_t nextDeclaredSize_ = 0;

    // Pipelines: one descriptor-set layout of every slot for the compute passes, one of the
    // composite's slots for its fragment stage.
    VkSampler sampler_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout pipelineLayout_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout graphicsSetLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout graphicsPipelineLayout_ = VK_NULL_HANDLE;
    struct CachedModule {
        const ShaderCode* code;
        VkShaderModule module;
    };
    struct CachedPipeline {
        char variant[core::kVariantNameSize];
        core::SwitchValues switches;
        VkPipeline pipeline;
    };
    std::vector<CachedModule> modules_;
    std::vector<CachedPipeline> pipelines_;

    // The constant ring: one aligned slot per call in flight, persistently mapped.
    VkBuffer constants_ = VK_NULL_HANDLE;
    VkDeviceMemory constantsMemory_ = VK_NULL_HANDLE;
    VkDeviceSize constantsStride_ = 0;
    VkDeviceSize constantsBytes_ = 0;
    uint8_t* constantsMapped_ = nullptr;

    // Targets, and the stand-ins bound where a shader declares a resource its pass does not use:
    // a 1x1 image (2D and 2D-array views) and a small buffer.
    core::TargetCache<TargetSet> targets_;
    TargetImage standIn_;
    VkImageView standInArrayView_ = VK_NULL_HANDLE;
    VkBuffer standInBuffer_ = VK_NULL_HANDLE;
    VkDeviceMemory standInBufferMemory_ = VK_NULL_HANDLE;
    VkDeviceSize standInBufferBytes_ = 0;
    bool standInsInitialised_ = false;

    // The graphics composite (custom blend states): one render pass per output format and sample
    // count, one framebuffer per output view, one pipeline per blend state.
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

    // Coverage: the host-readable slots of the core's ring, persistently mapped.
    core::CoverageRing coverage_;
    VkBuffer coverageReadback_ = VK_NULL_HANDLE;
    VkDeviceMemory coverageMemory_ = VK_NULL_HANDLE;
    VkDeviceSize coverageBytes_ = 0;
    uint32_t* coverageMapped_ = nullptr;

    // Timestamps: the queries of the core's ring.
    core::TimestampRing timestamps_;
    VkQueryPool queries_ = VK_NULL_HANDLE;
    double timestampPeriodNs_ = 1.0;
    uint64_t timestampMask_ = ~0ull;
};

}  // namespace hbao::vk

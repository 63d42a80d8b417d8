// A one-dispatch compute pipeline for a baseline shader (classic HBAO, the copy floor) with its
// own timestamps, on any Vulkan device: the benchmarks and the accuracy tools run the baselines
// on the same depth buffers as HBAO+. Bindings: 0 the frame constants (uniform buffer), 1 the
// depth (combined image sampler), 7 the RGBA8 output (storage image, GENERAL).
#pragma once

#include <vulkan/vulkan.h>

#include <vector>

namespace hbao::bench {

class ComputeBaseline {
public:
    static constexpr uint32_t kMaxRuns = 1024;
    // `groupX` x `groupY`: the shader's workgroup, which the dispatches cover the image with.
    ComputeBaseline(VkDevice device, VkPhysicalDevice physicalDevice, const uint32_t* code,
                    size_t bytes, uint32_t groupX, uint32_t groupY);
    ~ComputeBaseline();
    ComputeBaseline(const ComputeBaseline&) = delete;
    ComputeBaseline& operator=(const ComputeBaseline&) = delete;

    // Records `runs` dispatches back to back, each between two timestamps, into `cb`.
    void Record(VkCommandBuffer cb, VkBuffer constants, VkDeviceSize constantsBytes,
                VkImageView depth, VkImageLayout depthLayout, VkImageView output, uint32_t width,
                uint32_t height, uint32_t runs);
    // After the command buffer completed: each recorded run's milliseconds.
    std::vector<double> Milliseconds() const;

private:
    VkDevice device_;
    VkDescriptorSetLayout set_{};
    VkPipelineLayout layout_{};
    VkShaderModule module_{};
    VkPipeline pipeline_{};
    VkSampler sampler_{};
    VkQueryPool queries_{};
    PFN_vkCmdPushDescriptorSetKHR push_{};
    double period_ = 1.0;
    bool flushAfterStartStamp_ = false;  // a CPU device: see Record
    uint32_t recorded_ = 0;
    uint32_t groupX_, groupY_;
};

}  // namespace hbao::bench

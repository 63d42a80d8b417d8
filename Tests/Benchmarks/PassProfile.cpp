// What bounds each HBAO+ compute pass (figures, not a test). The default frame's passes run alone
// on their real inputs (the courtyard view, the targets the pass plan lays out, bound from the
// core's slot table), each beside variants of itself: ablations (its fetches replaced by
// constants, half the samples, the arithmetic of a sample reduced) and candidate redesigns, all
// compiled from the library's own shader sources with HBAO_PROFILE_* defines. A floor study
// times plain copies of the depth in several formats, group shapes and per-thread widths, and the
// hardware's own image copy. With --statistics it prints the driver's statistics of every
// pipeline (VK_KHR_pipeline_executable_properties: registers, spills, instruction counts).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "BenchmarkViews.h"
#include "Core/FrameConstants.h"
#include "Core/FrameSetup.h"
#include "Core/PassBindings.h"
#include "Core/ShaderVariants.h"
#include "Core/TargetLayout.h"
#include "ProceduralScene.h"
#include "ProfileShaders.inc"
#include "RHI/Vulkan/VulkanConversions.h"
#include "VulkanTestDevice.h"

namespace {

using hbao::testing::Median;
using hbao::testing::TestImage;
using hbao::testing::VulkanTestDevice;
namespace core = hbao::core;

void Check(VkResult r, const char* what) {
    if (r != VK_SUCCESS) {
        std::fprintf(stderr, "error: %s returned %d\n", what, static_cast<int>(r));
        std::exit(1);
    }
}

struct Code {
    const uint32_t* words;
    size_t bytes;
};

// One image of the profile: 2D or 2D array, sampled and storage, in GENERAL layout.
struct Image {
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;       // as the shaders declare it
    VkImageView arrayView = VK_NULL_HANDLE;  // always a 2D array view
};

class Profiler {
public:
    explicit Profiler(VulkanTestDevice& d) : d_(d) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(d.physicalDevice(), &p);
        period_ = p.limits.timestampPeriod;
        vkGetPhysicalDeviceMemoryProperties(d.physicalDevice(), &memory_);
        push_ = reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(
            vkGetDeviceProcAddr(d.device(), "vkCmdPushDescriptorSetKHR"));
        VkSamplerCreateInfo s{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
        s.magFilter = s.minFilter = VK_FILTER_NEAREST;
        s.addressModeU = s.addressModeV = s.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        Check(vkCreateSampler(d.device(), &s, nullptr, &sampler_), "vkCreateSampler");
        // Every slot of the core's table, and two more: for the candidate that reads the slice
        // depths as a buffer, and for the trials that write and read normals in slice order.
        VkDescriptorSetLayoutBinding b[core::kSlotCount + 2]{};
        for (uint32_t i = 0; i < core::kSlotCount; ++i)
            b[i] = {i, hbao::vk::ToDescriptorType(core::Slot(i).access), 1,
                    VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
        for (uint32_t i = core::kSlotCount; i < core::kSlotCount + 2; ++i)
            b[i] = {i, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
        VkDescriptorSetLayoutCreateInfo set{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
        set.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
        set.bindingCount = core::kSlotCount + 2;
        set.pBindings = b;
        Check(vkCreateDescriptorSetLayout(d.device(), &set, nullptr, &setLayout_),
              "vkCreateDescriptorSetLayout");
        VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
        layout.setLayoutCount = 1;
        layout.pSetLayouts = &setLayout_;
        Check(vkCreatePipelineLayout(d.device(), &layout, nullptr, &layout_),
              "vkCreatePipelineLayout");
        // The copies of the floor study bind as the benchmark's baselines do: constants, the
        // depth, and a storage image at binding 7.
        const VkDescriptorSetLayoutBinding copy[3] = {
            {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
            {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
            {7, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
        set.bindingCount = 3;
        set.pBindings = copy;
        Check(vkCreateDescriptorSetLayout(d.device(), &set, nullptr, &copySetLayout_),
              "vkCreateDescriptorSetLayout");
        layout.pSetLayouts = &copySetLayout_;
        Check(vkCreatePipelineLayout(d.device(), &layout, nullptr, &copyLayout_),
              "vkCreatePipelineLayout");
        VkQueryPoolCreateInfo q{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
        q.queryType = VK_QUERY_TYPE_TIMESTAMP;
        q.queryCount = 2 * kMaxRuns;
        Check(vkCreateQueryPool(d.device(), &q, nullptr, &queries_), "vkCreateQueryPool");
    }

    uint32_t MemoryType(uint32_t bits, VkMemoryPropertyFlags flags) const {
        for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
            if ((bits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & flags) == flags)
                return i;
        std::fprintf(stderr, "error: no memory type\n");
        std::exit(1);
    }

    Image MakeImage(VkFormat format, uint32_t w, uint32_t h, uint32_t layers, bool array,
                    VkImageUsageFlags usage) {
        Image im;
        VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
        info.imageType = VK_IMAGE_TYPE_2D;
        info.format = format;
        info.extent = {w, h, 1};
        info.mipLevels = 1;
        info.arrayLayers = layers;
        info.samples = VK_SAMPLE_COUNT_1_BIT;
        info.tiling = VK_IMAGE_TILING_OPTIMAL;
        info.usage = usage;
        Check(vkCreateImage(d_.device(), &info, nullptr, &im.image), "vkCreateImage");
        VkMemoryRequirements req;
        vkGetImageMemoryRequirements(d_.device(), im.image, &req);
        VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
        alloc.allocationSize = req.size;
        alloc.memoryTypeIndex = MemoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
        Check(vkAllocateMemory(d_.device(), &alloc, nullptr, &im.memory), "vkAllocateMemory");
        Check(vkBindImageMemory(d_.device(), im.image, im.memory, 0), "vkBindImageMemory");
        VkImageViewCreateInfo v{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        v.image = im.image;
        v.format = format;
        v.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, layers};
        v.viewType = VK_IMAGE_VIEW_TYPE_2D_ARRAY;
        Check(vkCreateImageView(d_.device(), &v, nullptr, &im.arrayView), "vkCreateImageView");
        im.view = im.arrayView;
        if (!array) {
            v.viewType = VK_IMAGE_VIEW_TYPE_2D;
            Check(vkCreateImageView(d_.device(), &v, nullptr, &im.view), "vkCreateImageView");
        }
        d_.Submit([&](VkCommandBuffer cb) {
            VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
            b.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
            b.newLayout = VK_IMAGE_LAYOUT_GENERAL;
            b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
            b.image = im.image;
            b.subresourceRange = v.subresourceRange;
            vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT,
                                 VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 0, nullptr, 0, nullptr, 1,
                                 &b);
        });
        images_.push_back(im);
        return im;
    }

    VkBuffer MakeBuffer(VkDeviceSize bytes) {
        VkDeviceMemory m = VK_NULL_HANDLE;
        VkBuffer b =
            AllocateBuffer(bytes,
                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                               VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                           VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, &m);
        buffers_.push_back({b, m});
        return b;
    }

    // A buffer's first `bytes`, through a host-visible copy made for the purpose.
    std::vector<uint32_t> ReadBuffer(VkBuffer source, VkDeviceSize bytes) {
        VkDeviceMemory m = VK_NULL_HANDLE;
        VkBuffer b = AllocateBuffer(
            bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
            VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT, &m);
        d_.Submit([&](VkCommandBuffer cb) {
            Barrier(cb);
            VkBufferCopy region{0, 0, bytes};
            vkCmdCopyBuffer(cb, source, b, 1, &region);
        });
        void* mapped = nullptr;
        Check(vkMapMemory(d_.device(), m, 0, bytes, 0, &mapped), "vkMapMemory");
        std::vector<uint32_t> words(bytes / 4);
        std::memcpy(words.data(), mapped, words.size() * 4);
        vkUnmapMemory(d_.device(), m);
        vkDestroyBuffer(d_.device(), b, nullptr);
        vkFreeMemory(d_.device(), m, nullptr);
        return words;
    }

    // A compute pipeline of `code` specialised on `switches`, with statistics captured when the
    // device offers them.
    VkPipeline MakePipeline(const std::string& name, Code code, const core::SwitchValues& sw,
                            bool copy = false) {
        VkShaderModuleCreateInfo m{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
        m.codeSize = code.bytes;
        m.pCode = code.words;
        VkShaderModule module = VK_NULL_HANDLE;
        Check(vkCreateShaderModule(d_.device(), &m, nullptr, &module), "vkCreateShaderModule");
        VkSpecializationMapEntry entries[core::kSwitchCount];
        for (uint32_t i = 0; i < core::kSwitchCount; ++i)
            entries[i] = {core::Switches()[i].id, i * 4u, 4u};
        VkSpecializationInfo spec{core::kSwitchCount, entries, sizeof(sw.values), sw.values};
        VkComputePipelineCreateInfo p{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
        if (d_.pipelineStatistics()) p.flags = VK_PIPELINE_CREATE_CAPTURE_STATISTICS_BIT_KHR;
        p.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
        p.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
        p.stage.module = module;
        p.stage.pName = "main";
        p.stage.pSpecializationInfo = &spec;
        p.layout = copy ? copyLayout_ : layout_;
        VkPipeline pipeline = VK_NULL_HANDLE;
        Check(vkCreateComputePipelines(d_.device(), VK_NULL_HANDLE, 1, &p, nullptr, &pipeline),
              "vkCreateComputePipelines");
        vkDestroyShaderModule(d_.device(), module, nullptr);
        pipelines_.push_back({name, pipeline});
        pipelineLayouts_[pipeline] = p.layout;
        return pipeline;
    }

    void PrintStatistics() const {
        if (!d_.pipelineStatistics()) {
            std::printf(
                "\npipeline statistics: VK_KHR_pipeline_executable_properties not offered\n");
            return;
        }
        auto properties = reinterpret_cast<PFN_vkGetPipelineExecutablePropertiesKHR>(
            vkGetDeviceProcAddr(d_.device(), "vkGetPipelineExecutablePropertiesKHR"));
        auto statistics = reinterpret_cast<PFN_vkGetPipelineExecutableStatisticsKHR>(
            vkGetDeviceProcAddr(d_.device(), "vkGetPipelineExecutableStatisticsKHR"));
        std::printf("\npipeline statistics (VK_KHR_pipeline_executable_properties)\n");
        for (const auto& [name, pipeline] : pipelines_) {
            VkPipelineInfoKHR info{VK_STRUCTURE_TYPE_PIPELINE_INFO_KHR};
            info.pipeline = pipeline;
            uint32_t count = 0;
            Check(properties(d_.device(), &info, &count, nullptr),
                  "GetPipelineExecutableProperties");
            std::vector<VkPipelineExecutablePropertiesKHR> execs(
                count, {VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_PROPERTIES_KHR});
            Check(properties(d_.device(), &info, &count, execs.data()),
                  "GetPipelineExecutableProperties");
            for (uint32_t e = 0; e < count; ++e) {
                VkPipelineExecutableInfoKHR exec{VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_INFO_KHR};
                exec.pipeline = pipeline;
                exec.executableIndex = e;
                uint32_t n = 0;
                Check(statistics(d_.device(), &exec, &n, nullptr),
                      "GetPipelineExecutableStatistics");
                std::vector<VkPipelineExecutableStatisticKHR> stats(
                    n, {VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_STATISTIC_KHR});
                Check(statistics(d_.device(), &exec, &n, stats.data()),
                      "GetPipelineExecutableStatistics");
                std::printf("  %-34s %s (subgroup %u):", name.c_str(), execs[e].name,
                            execs[e].subgroupSize);
                for (const auto& s : stats) {
                    std::printf(" %s=", s.name);
                    switch (s.format) {
                        case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_BOOL32_KHR:
                            std::printf("%u", s.value.b32);
                            break;
                        case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_INT64_KHR:
                            std::printf("%lld", static_cast<long long>(s.value.i64));
                            break;
                        case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_UINT64_KHR:
                            std::printf("%llu", static_cast<unsigned long long>(s.value.u64));
                            break;
                        default:
                            std::printf("%g", s.value.f64);
                            break;
                    }
                }
                std::printf("\n");
            }
        }
    }

    // Runs `record` `runs` times, each between two timestamps with a barrier after, and returns
    // the median of the runs after the first `warmup`. Before that it keeps the GPU busy with the
    // same work for at least 0.2 s of wall time, 1.5 s on the first call after the CPU's ray cast
    // (seconds at 3840x2160, see ClockWentIdle): there a GPU sits at idle clocks (an H200 here
    // read 345 MHz idle and 1980 MHz under load), and runs that end before the clocks come back
    // up time the clock's ramp, not the pass. 0.2 s after the ray cast was not enough: an H200's
    // first 4K rows read 1.8-2.6x the benchmark's figures for the same passes.
    // After CPU work long enough for the GPU to clock down: the next Time spins longer.
    void ClockWentIdle() { spin_ = std::chrono::milliseconds(1500); }

    double Time(uint32_t warmup, uint32_t runs,
                const std::function<void(VkCommandBuffer)>& record) {
        const uint32_t total = std::min(warmup + runs, kMaxRuns);
        const auto spinStart = std::chrono::steady_clock::now();
        do {
            d_.Submit([&](VkCommandBuffer cb) {
                for (uint32_t i = 0; i < total; ++i) {
                    record(cb);
                    Barrier(cb);
                }
            });
        } while (std::chrono::steady_clock::now() - spinStart < spin_);
        spin_ = std::chrono::milliseconds(200);
        d_.Submit([&](VkCommandBuffer cb) {
            vkCmdResetQueryPool(cb, queries_, 0, 2 * total);
            for (uint32_t i = 0; i < total; ++i) {
                vkCmdWriteTimestamp(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, queries_, 2 * i);
                Barrier(cb);
                record(cb);
                vkCmdWriteTimestamp(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, queries_, 2 * i + 1);
                Barrier(cb);
            }
        });
        std::vector<uint64_t> t(2 * total);
        Check(vkGetQueryPoolResults(d_.device(), queries_, 0, 2 * total, t.size() * 8, t.data(), 8,
                                    VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
              "vkGetQueryPoolResults");
        std::vector<double> ms;
        for (uint32_t i = warmup; i < total; ++i)
            ms.push_back(double(t[2 * i + 1] - t[2 * i]) * period_ * 1e-6);
        return Median(ms);
    }

    static void Barrier(VkCommandBuffer cb) {
        VkMemoryBarrier m{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
        m.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
        m.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT |
                          VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
        const VkPipelineStageFlags stages =
            VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT;
        vkCmdPipelineBarrier(cb, stages, stages, 0, 1, &m, 0, nullptr, 0, nullptr);
    }

    void Push(VkCommandBuffer cb, VkPipeline pipeline, std::vector<VkWriteDescriptorSet>& writes) {
        vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
        push_(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipelineLayouts_.at(pipeline), 0,
              static_cast<uint32_t>(writes.size()), writes.data());
    }

    VkSampler sampler() const { return sampler_; }

    ~Profiler() {
        VkDevice dev = d_.device();
        vkDeviceWaitIdle(dev);
        for (auto& [name, p] : pipelines_)
            vkDestroyPipeline(dev, p, nullptr);
        for (Image& im : images_) {
            if (im.view != im.arrayView) vkDestroyImageView(dev, im.view, nullptr);
            vkDestroyImageView(dev, im.arrayView, nullptr);
            vkDestroyImage(dev, im.image, nullptr);
            vkFreeMemory(dev, im.memory, nullptr);
        }
        for (auto& [b, m] : buffers_) {
            vkDestroyBuffer(dev, b, nullptr);
            vkFreeMemory(dev, m, nullptr);
        }
        vkDestroyQueryPool(dev, queries_, nullptr);
        vkDestroyPipelineLayout(dev, layout_, nullptr);
        vkDestroyDescriptorSetLayout(dev, setLayout_, nullptr);
        vkDestroyPipelineLayout(dev, copyLayout_, nullptr);
        vkDestroyDescriptorSetLayout(dev, copySetLayout_, nullptr);
        vkDestroySampler(dev, sampler_, nullptr);
    }

private:
    static constexpr uint32_t kMaxRuns = 512;
    VkBuffer AllocateBuffer(VkDeviceSize bytes, VkBufferUsageFlags usage,
                            VkMemoryPropertyFlags memoryFlags, VkDeviceMemory* memory) {
        VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
        info.size = bytes;
        info.usage = usage;
        VkBuffer b = VK_NULL_HANDLE;
        Check(vkCreateBuffer(d_.device(), &info, nullptr, &b), "vkCreateBuffer");
        VkMemoryRequirements req;
        vkGetBufferMemoryRequirements(d_.device(), b, &req);
        VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
        alloc.allocationSize = req.size;
        alloc.memoryTypeIndex = MemoryType(req.memoryTypeBits, memoryFlags);
        Check(vkAllocateMemory(d_.device(), &alloc, nullptr, memory), "vkAllocateMemory");
        Check(vkBindBufferMemory(d_.device(), b, *memory, 0), "vkBindBufferMemory");
        return b;
    }

    VulkanTestDevice& d_;
    std::chrono::milliseconds spin_{1500};
    double period_ = 1.0;
    VkPhysicalDeviceMemoryProperties memory_{};
    PFN_vkCmdPushDescriptorSetKHR push_ = nullptr;
    VkSampler sampler_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout copySetLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout copyLayout_ = VK_NULL_HANDLE;
    std::map<VkPipeline, VkPipelineLayout> pipelineLayouts_;
    VkQueryPool queries_ = VK_NULL_HANDLE;
    std::vector<std::pair<std::string, VkPipeline>> pipelines_;
    std::vector<Image> images_;
    std::vector<std::pair<VkBuffer, VkDeviceMemory>> buffers_;
};

// A variant of a pass: another module (or the pass's own), other switch values, another grid.
struct Variant {
    std::string name;
    Code code;
    std::function<void(core::SwitchValues&)> adjust;  // may be empty
    uint32_t groups[3] = {0, 0, 0};                   // 0: the plan's
    // Whether it writes the pass's target, so that its max |diff| against the shipped pass means
    // something (a trial that only fills a buffer for the next does not).
    bool writesTarget = true;
};

constexpr const char* kLinearizeNormalsTrial = "trial: also the slice-order normals";
constexpr const char* kCoarseNormalsTrial = "trial: slice-order normals written alone";

struct Row {
    std::string size, pass, variant;
    double ms;
    double gbPerSecond;           // bytes the pass must move / time; 0 where not meaningful
    double maxDifference = -1.0;  // largest |value - as shipped| of what it writes; < 0: none
    int coverageDiffers = -1;     // LinearizeDepth: 1 if its coverage counts differ; < 0: none
};

double MaxDifference(const std::vector<float>& a, const std::vector<float>& b) {
    if (a.size() != b.size()) return 1e30;
    double m = 0.0;
    for (size_t i = 0; i < a.size(); ++i)
        m = std::max(m, a[i] == b[i] ? 0.0 : std::abs(double(a[i]) - double(b[i])));
    return m;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"HBAO+ pass profile: each compute pass beside its ablations and candidates"};
    std::vector<std::string> sizes = {"1920x1080", "3840x2160"};
    uint32_t frames = 100, warmup = 20;
    bool statistics = false, validation = false, check = false;
    std::string json = "pass_profile.json";
    app.add_option("--size", sizes, "WxH, repeatable");
    app.add_option("--frames", frames, "measured runs per variant")->check(CLI::Range(1, 400));
    app.add_option("--warmup", warmup, "runs before measuring")->check(CLI::Range(0, 100));
    app.add_flag("--statistics", statistics, "print the driver's pipeline statistics");
    app.add_flag("--validation", validation,
                 "run with the Khronos validation layer; any message fails the run");
    app.add_flag("--check-candidates", check,
                 "fail unless every candidate writes what the shipped pass writes");
    app.add_option("--json", json, "where to write the figures");
    CLI11_PARSE(app, argc, argv);

    VulkanTestDevice d(validation);
    if (!d.ok()) {
        std::fprintf(stderr, "error: %s\n", d.error().c_str());
        return 1;
    }
    std::printf("device: %s\n", d.deviceName().c_str());
    Profiler prof(d);
    std::vector<Row> rows;
    bool statisticsPrinted = false;
    VkBuffer dramFrom = VK_NULL_HANDLE, dramTo = VK_NULL_HANDLE;  // the DRAM floor's, made once

    for (const std::string& size : sizes) {
        uint32_t w = 0, h = 0;
        if (!hbao::testing::ParseBenchmarkSize(size, &w, &h)) return 2;
        const hbao::testing::BenchmarkView& view = hbao::testing::kBenchmarkViews[0];
        hbao::scenes::Camera camera;
        const auto scene =
            hbao::testing::RenderBenchmarkView(view, hbao::scenes::Convention::D3D, w, h, &camera);
        prof.ClockWentIdle();

        hbao::Parameters parameters = hbao::testing::BenchmarkConfigs(view).front().parameters;
        core::FrameDesc frame;
        frame.depth.projection = hbao::scenes::ToProjection(camera);
        frame.depthTexture = frame.outputTexture = {w, h, 1};
        frame.classifiesTiles = true;
        core::FrameSetup setup;
        hbao::Result made = core::PrepareFrame(frame, parameters, &setup);
        if (!made) {
            std::fprintf(stderr, "error: PrepareFrame: %s\n", made.detail);
            return 1;
        }
        const core::PassPlan& plan = setup.plan;
        const core::TargetLayout layout = core::BuildTargetLayout(plan);

        // The inputs: the hardware depth as the application gives it (D32), the same values in
        // an R32F colour image for the floor study, and the RGBA8 output.
        TestImage depth = d.CreateImage(VK_FORMAT_D32_SFLOAT, w, h, VK_IMAGE_USAGE_SAMPLED_BIT);
        d.Upload(depth, scene.hardwareDepth.texels.data(), scene.hardwareDepth.texels.size() * 4,
                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        TestImage colourDepth =
            d.CreateImage(VK_FORMAT_R32_SFLOAT, w, h,
                          VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
        d.Upload(colourDepth, scene.hardwareDepth.texels.data(),
                 scene.hardwareDepth.texels.size() * 4, VK_IMAGE_LAYOUT_GENERAL);
        const VkImageUsageFlags rw = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                     VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                     VK_IMAGE_USAGE_TRANSFER_DST_BIT;
        Image output = prof.MakeImage(VK_FORMAT_R8G8B8A8_UNORM, w, h, 1, false, rw);
        Image outputR32 = prof.MakeImage(VK_FORMAT_R32_SFLOAT, w, h, 1, false, rw);
        Image outputR16 = prof.MakeImage(VK_FORMAT_R16_SFLOAT, w, h, 1, false, rw);
        Image outputR8 = prof.MakeImage(VK_FORMAT_R8_UNORM, w, h, 1, false, rw);

        std::map<core::TargetId, Image> targets;
        for (uint32_t i = 0; i < layout.count; ++i) {
            const core::InternalTarget& t = layout.targets[i];
            targets[t.id] = prof.MakeImage(hbao::vk::ToVkFormat(t.format), t.width, t.height,
                                           t.layers, core::IsLayered(t.id), rw);
        }
        // Stand-ins for declared slots a pass does not use.
        Image standIn2D = prof.MakeImage(VK_FORMAT_R16_SFLOAT, 1, 1, 1, false, rw);
        Image standInArray = prof.MakeImage(VK_FORMAT_R16_SFLOAT, 1, 1, 1, true, rw);
        const VkDeviceSize tileBytes = core::TileBufferBytes(plan.tileCount);
        VkBuffer tiles = prof.MakeBuffer(tileBytes);
        VulkanTestDevice::HelperBuffer ubo = d.CreateHostBuffer(
            sizeof(hbao::shader::HBAOFrameConstants), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
        core::BuildFrameConstants(setup, frame.output,
                                  static_cast<hbao::shader::HBAOFrameConstants*>(ubo.mapped));

        // What a pass writes, read back: every slice of AO, the x-blurred AO, or the output.
        auto snapshot = [&](core::PassKind kind) {
            std::vector<float> all;
            auto add = [&](VkImage image, VkFormat format, uint32_t tw, uint32_t th, uint32_t layer,
                           uint32_t channels) {
                std::vector<float> v =
                    d.Download(image, format, tw, th, layer, VK_IMAGE_LAYOUT_GENERAL);
                for (size_t i = 0; i < v.size(); i += channels)
                    all.push_back(v[i]);
            };
            if (kind == core::PassKind::CoarseAO || kind == core::PassKind::LinearizeDepth) {
                const core::InternalTarget* t =
                    layout.Find(kind == core::PassKind::CoarseAO ? core::TargetId::SliceAO
                                                                 : core::TargetId::SliceDepth);
                for (uint32_t l = 0; l < t->layers; ++l)
                    add(targets.at(t->id).image, hbao::vk::ToVkFormat(t->format), t->width,
                        t->height, l, 1);
            } else if (kind == core::PassKind::BlurX) {
                const core::InternalTarget* t = layout.Find(core::TargetId::BlurredX);
                add(targets.at(t->id).image, hbao::vk::ToVkFormat(t->format), t->width, t->height,
                    0, 1);
            } else if (kind == core::PassKind::BlurY) {
                add(output.image, VK_FORMAT_R8G8B8A8_UNORM, w, h, 0, 4);
            }
            return all;
        };

        // The descriptor writes of a pass from the resolved slot table. Storage for the infos
        // lives in the vectors given.
        std::vector<VkDescriptorImageInfo> imageInfos(32);
        std::vector<VkDescriptorBufferInfo> bufferInfos(4);
        auto writesFor = [&](const core::PlannedPass& pass) {
            std::vector<VkWriteDescriptorSet> writes;
            const core::PassBindingList list = core::ResolveBindings(plan, layout, pass, false);
            uint32_t ni = 0, nb = 0;
            for (uint32_t i = 0; i < list.count; ++i) {
                const core::PassBinding& b = list.bindings[i];
                const core::SlotInfo& slot = core::Slot(b.slot);
                VkWriteDescriptorSet wr{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
                wr.dstBinding = b.slot;
                wr.descriptorCount = 1;
                wr.descriptorType = hbao::vk::ToDescriptorType(slot.access);
                if (slot.access == core::SlotAccess::UniformBuffer ||
                    slot.access == core::SlotAccess::StorageBuffer) {
                    bufferInfos[nb] = slot.access == core::SlotAccess::UniformBuffer
                                          ? VkDescriptorBufferInfo{ubo.buffer, 0, VK_WHOLE_SIZE}
                                          : VkDescriptorBufferInfo{tiles, 0, VK_WHOLE_SIZE};
                    wr.pBufferInfo = &bufferInfos[nb++];
                } else {
                    VkImageView v = VK_NULL_HANDLE;
                    VkImageLayout l = VK_IMAGE_LAYOUT_GENERAL;
                    switch (b.resource) {
                        case core::Resource::InputDepth:
                        case core::Resource::InputSecondDepth:
                        case core::Resource::InputNormals:
                            v = depth.view;
                            l = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
                            break;
                        case core::Resource::Target: {
                            const Image& t = targets.at(b.target);
                            v = slot.shape == core::SlotShape::Array2D ? t.arrayView : t.view;
                            break;
                        }
                        case core::Resource::Output:
                            v = output.view;
                            break;
                        default:
                            v = slot.shape == core::SlotShape::Array2D ? standInArray.arrayView
                                                                       : standIn2D.view;
                            break;
                    }
                    imageInfos[ni] = {
                        slot.access == core::SlotAccess::Sampled ? prof.sampler() : VK_NULL_HANDLE,
                        v, l};
                    wr.pImageInfo = &imageInfos[ni++];
                }
                writes.push_back(wr);
            }
            return writes;
        };

        // Bytes a pass must move at the least: what it reads once and writes once.
        const double pixels = double(w) * h;
        auto leastBytes = [&](core::PassKind k) {
            switch (k) {
                case core::PassKind::LinearizeDepth:
                    return pixels * (4 + 4 + 2);
                case core::PassKind::CoarseAO:
                    return pixels * (2 + 4 + 2);
                case core::PassKind::BlurX:
                    return pixels * (2 + 4 + 2);
                case core::PassKind::BlurY:
                    return pixels * (2 + 4 + 4);
                default:
                    return 0.0;
            }
        };

        std::map<core::PassKind, std::vector<Variant>> variants;
        auto steps = [](int n) {
            return [n](core::SwitchValues& s) { s[core::SwitchId::HBAO_STEP_COUNT] = n; };
        };
        variants[core::PassKind::LinearizeDepth] = {
            {"as shipped", PROFILE_CODE(LinearizeDepth)},
            {"coverage not counted", PROFILE_CODE(LinearizeDepth_no_coverage)},
            {"coverage without the out-of-reach test",
             PROFILE_CODE(LinearizeDepth_coverage_no_reach)},
            {"candidate: coverage added a subgroup first",
             PROFILE_CODE(LinearizeDepth_coverage_subgroup)},
            {"candidate: coverage in a word a pixel", PROFILE_CODE(LinearizeDepth_coverage_words)},
            {"candidate: coverage branch not flattened",
             PROFILE_CODE(LinearizeDepth_coverage_dont_flatten)},
            // What the counts' two global atomics a counting group cost.
            {"coverage not added to the tile buffer",
             PROFILE_CODE(LinearizeDepth_coverage_no_global)},
            {"candidate: slices stored through shared memory",
             PROFILE_CODE(LinearizeDepth_transposed)},
            // A trial: it also writes the packed slice-order normals CoarseAO's trial reads
            // (its targets must equal the shipped pass's; the normals are compared below).
            {kLinearizeNormalsTrial, PROFILE_CODE(LinearizeDepth_slice_normals)}};
        variants[core::PassKind::CoarseAO] = {
            {"as shipped", PROFILE_CODE(CoarseAO)},
            {"half the samples (StepCount 2)", PROFILE_CODE(CoarseAO), steps(2)},
            {"twice the samples (StepCount 8)", PROFILE_CODE(CoarseAO), steps(8)},
            {"sample depths not fetched", PROFILE_CODE(CoarseAO_constant_samples)},
            {"normal not rebuilt", PROFILE_CODE(CoarseAO_constant_normal)},
            {"sample arithmetic reduced", PROFILE_CODE(CoarseAO_cheap_sample)},
            {"no fetch, no arithmetic", PROFILE_CODE(CoarseAO_constant_cheap)},
            // The texture path's share: every sample fetched twice (the same texel), against the
            // same extra arithmetic without the second fetch.
            {"each sample fetched twice", PROFILE_CODE(CoarseAO_double_fetch)},
            {"twice's arithmetic, one fetch", PROFILE_CODE(CoarseAO_double_fetch_twin)},
            {"candidate: shared depth tile",
             PROFILE_CODE(CoarseAO_shared_depth),
             {},
             {(setup.quarterWidth + 3) / 4, (setup.quarterHeight + 3) / 4, 1}},
            {"candidate: samples from a buffer", PROFILE_CODE(CoarseAO_buffer_samples)},
            {"candidate: groups of 16x4 texels",
             PROFILE_CODE(CoarseAO_16x4),
             {},
             {(setup.quarterWidth + 15) / 16, (setup.quarterHeight + 3) / 4, 4}},
            {"candidate: groups of 32x2 texels",
             PROFILE_CODE(CoarseAO_32x2),
             {},
             {(setup.quarterWidth + 31) / 32, (setup.quarterHeight + 1) / 2, 4}},
            {"candidate: buffer, groups of 16x4",
             PROFILE_CODE(CoarseAO_buffer_16x4),
             {},
             {(setup.quarterWidth + 15) / 16, (setup.quarterHeight + 3) / 4, 4}},
            {"candidate: buffer, groups of 32x2",
             PROFILE_CODE(CoarseAO_buffer_32x2),
             {},
             {(setup.quarterWidth + 31) / 32, (setup.quarterHeight + 1) / 2, 4}},
            // Fewer registers, more resident warps: the sample loops kept rolled.
            {"candidate: direction loop rolled", PROFILE_CODE(CoarseAO_rolled_directions)},
            {"candidate: both sample loops rolled", PROFILE_CODE(CoarseAO_rolled_steps)},
            {"candidate: shared depth tile + buffer",
             PROFILE_CODE(CoarseAO_shared_buffer),
             {},
             {(setup.quarterWidth + 3) / 4, (setup.quarterHeight + 3) / 4, 1}},
            // Trials, not candidates: the packed normal differs from the rebuilt one by its
            // rounding, so they are not held to the shipped output. The first fills the buffer
            // the second reads.
            {kCoarseNormalsTrial, PROFILE_CODE(CoarseAO_write_slice_normals), {}, {0, 0, 0}, false},
            {"trial: normal read from slice order", PROFILE_CODE(CoarseAO_slice_normals)},
        };
        // FP16 arithmetic where the device has it: not held to the shipped output (its terms
        // round to FP16), its max |diff| printed all the same.
        if (d.float16()) {
            variants[core::PassKind::CoarseAO].push_back(
                {"trial: sample terms of two directions in f16vec2",
                 PROFILE_CODE(CoarseAO_half_paired_terms)});
        }
        variants[core::PassKind::BlurX] = {
            {"as shipped", PROFILE_CODE(BlurAO)},
            {"tap depths not fetched", PROFILE_CODE(BlurAO_constant_depth)},
            {"tap AO not fetched", PROFILE_CODE(BlurAO_constant_ao)},
            {"output stored without reading it", PROFILE_CODE(BlurAO_store_only)},
        };
        variants[core::PassKind::BlurY] = variants[core::PassKind::BlurX];

        // The tile buffer as each call starts it: nearest keys all ones, the rest zero.
        auto resetTiles = [&](VkCommandBuffer cb) {
            const VkDeviceSize nearest = VkDeviceSize{plan.tileCount} * 4;
            if (nearest > 0) vkCmdFillBuffer(cb, tiles, 0, nearest, 0xffffffffu);
            vkCmdFillBuffer(cb, tiles, nearest, VK_WHOLE_SIZE, 0u);
        };
        // Fill every target once, in plan order, so each pass reads real data.
        d.Submit(resetTiles);
        // The shipped variant of each pass, made once: it fills the targets and, after a pass's
        // variants, restores what the next pass reads.
        std::map<core::PassKind, VkPipeline> shippedPipelines;
        auto runShipped = [&](const core::PlannedPass& pass) {
            VkPipeline& p = shippedPipelines[pass.kind];
            if (p == VK_NULL_HANDLE) {
                p = prof.MakePipeline(std::string(core::PassName(pass.kind)) + " (shipped)",
                                      variants.at(pass.kind).front().code,
                                      core::PassSwitchValues(plan.features, pass));
            }
            auto writes = writesFor(pass);
            d.Submit([&](VkCommandBuffer cb) {
                Profiler::Barrier(cb);
                prof.Push(cb, p, writes);
                vkCmdDispatch(cb, pass.groups[0], pass.groups[1], pass.groups[2]);
            });
        };
        for (uint32_t i = 0; i < plan.count; ++i)
            if (variants.count(plan.passes[i].kind) != 0) runShipped(plan.passes[i]);

        // The candidate that reads slice depths as a buffer gets a copy of the slice target.
        const core::InternalTarget* sliceTarget = layout.Find(core::TargetId::SliceDepth);
        const VkDeviceSize sliceBytes =
            (sliceTarget->Bytes() + 3) / 4 * 4;  // R16F: two bytes a texel, whole words
        VkBuffer sliceHalves = prof.MakeBuffer(sliceBytes);
        d.Submit([&](VkCommandBuffer cb) {
            Profiler::Barrier(cb);
            VkBufferImageCopy region{};
            region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, sliceTarget->layers};
            region.imageExtent = {sliceTarget->width, sliceTarget->height, 1};
            // Through TRANSFER_SRC and back, as the validation layer's performance checks want.
            VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
            b.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
            b.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
            b.oldLayout = VK_IMAGE_LAYOUT_GENERAL;
            b.newLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
            b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
            b.image = targets.at(core::TargetId::SliceDepth).image;
            b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, sliceTarget->layers};
            vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                                 VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0, nullptr, 1, &b);
            vkCmdCopyImageToBuffer(cb, b.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, sliceHalves,
                                   1, &region);
            std::swap(b.oldLayout, b.newLayout);
            b.srcAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
            b.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
            vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT,
                                 VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 0, nullptr, 0, nullptr, 1,
                                 &b);
        });
        VkDescriptorBufferInfo sliceHalvesInfo{sliceHalves, 0, VK_WHOLE_SIZE};
        // Four bytes a slice texel for the trials' normals.
        const VkDeviceSize sliceNormalBytes =
            VkDeviceSize{setup.quarterWidth} * setup.quarterHeight * 16 * 4;
        VkBuffer sliceNormals = prof.MakeBuffer(sliceNormalBytes);
        std::vector<uint32_t> linearizeNormals;
        VkDescriptorBufferInfo sliceNormalsInfo{sliceNormals, 0, VK_WHOLE_SIZE};
        // One run of a LinearizeDepth variant with its tile buffer reset: its coverage words.
        auto countCoverage = [&](VkPipeline p, std::vector<VkWriteDescriptorSet>& writes,
                                 const uint32_t* g) {
            d.Submit([&](VkCommandBuffer cb) {
                Profiler::Barrier(cb);
                resetTiles(cb);
                Profiler::Barrier(cb);
                prof.Push(cb, p, writes);
                vkCmdDispatch(cb, g[0], g[1], g[2]);
            });
            const std::vector<uint32_t> words = prof.ReadBuffer(tiles, tileBytes);
            return std::vector<uint32_t>(words.begin() + 2 * plan.tileCount, words.end());
        };
        size_t fusedRow = SIZE_MAX;
        std::vector<float> fusedOutput;

        for (uint32_t i = 0; i < plan.count; ++i) {
            const core::PlannedPass& pass = plan.passes[i];
            auto found = variants.find(pass.kind);
            if (found == variants.end()) continue;
            if (pass.kind == core::PassKind::BlurY) {
                // Both axes in one pass, against BlurX + BlurY: BlurX's resources and the output.
                const core::PlannedPass* blurX = plan.Find(core::PassKind::BlurX);
                core::SwitchValues sw = core::PassSwitchValues(plan.features, pass);
                VkPipeline p = prof.MakePipeline("BlurXY / candidate: one fused pass",
                                                 PROFILE_CODE(BlurAO_fused), sw);
                auto writes = writesFor(*blurX);
                VkDescriptorImageInfo out{VK_NULL_HANDLE, output.view, VK_IMAGE_LAYOUT_GENERAL};
                for (VkWriteDescriptorSet& wr : writes)
                    if (wr.dstBinding == HBAO_SLOT_OUTPUT) wr.pImageInfo = &out;
                const double ms = prof.Time(warmup, frames, [&](VkCommandBuffer cb) {
                    prof.Push(cb, p, writes);
                    vkCmdDispatch(cb, pass.groups[0], pass.groups[1], pass.groups[2]);
                });
                rows.push_back({size, "BlurXY", "candidate: one fused pass", ms,
                                pixels * (2 + 4 + 4) / (ms * 1e-3) * 1e-9});
                fusedRow = rows.size() - 1;
                fusedOutput = snapshot(core::PassKind::BlurY);
                // Other group shapes for the fused pass, held to its output: taller groups share
                // the x pass's apron rows among more pixels (1.5 x-blurred values a pixel in 16x16
                // groups, 1.25 in 8x32 or 16x32, 1.125 in 8x64), a tile row pitch of 20 words puts
                // the four rows of 8 a warp reads in 8x32 groups on different shared-memory banks.
                // Then its ablations, in the shipped shape: what its loads into shared memory
                // cost, and what its taps' weights cost.
                struct FusedVariant {
                    const char* name;
                    Code code;
                    uint32_t x, y;
                };
                const FusedVariant fusedVariants[] = {
                    {"candidate: fused, groups of 8x32", PROFILE_CODE(BlurAO_fused_8x32), 8, 32},
                    {"candidate: fused, groups of 8x32, rows 20 apart",
                     PROFILE_CODE(BlurAO_fused_8x32_stride20), 8, 32},
                    {"candidate: fused, groups of 16x32", PROFILE_CODE(BlurAO_fused_16x32), 16, 32},
                    {"candidate: fused, groups of 8x64", PROFILE_CODE(BlurAO_fused_8x64), 8, 64},
                    {"tile loads made from positions", PROFILE_CODE(BlurAO_fused_constant_loads),
                     HBAO_BLUR_GROUP_X, HBAO_BLUR_GROUP_Y},
                    {"tap weights without exp2", PROFILE_CODE(BlurAO_fused_cheap_weight),
                     HBAO_BLUR_GROUP_X, HBAO_BLUR_GROUP_Y},
                };
                for (const FusedVariant& v : fusedVariants) {
                    VkPipeline variant =
                        prof.MakePipeline(std::string("BlurXY / ") + v.name, v.code, sw);
                    const uint32_t gx = (w + v.x - 1) / v.x, gy = (h + v.y - 1) / v.y;
                    const double variantMs = prof.Time(warmup, frames, [&](VkCommandBuffer cb) {
                        prof.Push(cb, variant, writes);
                        vkCmdDispatch(cb, gx, gy, 1);
                    });
                    rows.push_back({size, "BlurXY", v.name, variantMs,
                                    pixels * (2 + 4 + 4) / (variantMs * 1e-3) * 1e-9});
                    // A candidate is held to the fused pass's output; an ablation by design not.
                    if (std::string_view(v.name).rfind("candidate", 0) == 0)
                        rows.back().maxDifference =
                            MaxDifference(snapshot(core::PassKind::BlurY), fusedOutput);
                }
            }
            std::vector<float> shipped;
            std::vector<uint32_t> shippedCoverage;
            for (const Variant& v : found->second) {
                core::SwitchValues sw = core::PassSwitchValues(plan.features, pass);
                if (v.adjust) v.adjust(sw);
                const std::string name = std::string(core::PassName(pass.kind)) + " / " + v.name;
                VkPipeline p = prof.MakePipeline(name, v.code, sw);
                const uint32_t* g = v.groups[0] ? v.groups : pass.groups;
                auto writes = writesFor(pass);
                if (pass.kind == core::PassKind::LinearizeDepth) {
                    VkWriteDescriptorSet wr{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
                    wr.dstBinding = core::kSlotCount + 1;
                    wr.descriptorCount = 1;
                    wr.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
                    wr.pBufferInfo = &sliceNormalsInfo;
                    writes.push_back(wr);
                }
                if (pass.kind == core::PassKind::CoarseAO) {
                    VkWriteDescriptorSet wr{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
                    wr.dstBinding = core::kSlotCount;
                    wr.descriptorCount = 1;
                    wr.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
                    wr.pBufferInfo = &sliceHalvesInfo;
                    writes.push_back(wr);
                    wr.dstBinding = core::kSlotCount + 1;
                    wr.pBufferInfo = &sliceNormalsInfo;
                    writes.push_back(wr);
                }
                const double ms = prof.Time(warmup, frames, [&](VkCommandBuffer cb) {
                    prof.Push(cb, p, writes);
                    vkCmdDispatch(cb, g[0], g[1], g[2]);
                });
                rows.push_back({size, core::PassName(pass.kind), v.name, ms,
                                leastBytes(pass.kind) / (ms * 1e-3) * 1e-9});
                // The normals LinearizeDepth's trial stored, against those CoarseAO's trial
                // rebuilds from the full-resolution target: the same function on the same depths.
                if (v.name == kLinearizeNormalsTrial) {
                    linearizeNormals = prof.ReadBuffer(sliceNormals, sliceNormalBytes);
                }
                if (v.name == kCoarseNormalsTrial && !linearizeNormals.empty()) {
                    const std::vector<uint32_t> rebuilt =
                        prof.ReadBuffer(sliceNormals, sliceNormalBytes);
                    size_t differ = 0;
                    for (size_t k = 0; k < rebuilt.size(); ++k)
                        differ += rebuilt[k] != linearizeNormals[k];
                    std::printf(
                        "%s: LinearizeDepth's slice normals against CoarseAO's: %zu of %zu "
                        "packed normals differ\n",
                        size.c_str(), differ, rebuilt.size());
                }
                if (pass.kind == core::PassKind::LinearizeDepth) {
                    // The coverage counters of one run from zero, against the shipped pass's.
                    const std::vector<uint32_t> counted = countCoverage(p, writes, g);
                    if (shippedCoverage.empty()) shippedCoverage = counted;
                    rows.back().coverageDiffers = counted != shippedCoverage ? 1 : 0;
                }
                if (!v.writesTarget) continue;
                std::vector<float> written = snapshot(pass.kind);
                if (shipped.empty()) shipped = written;
                rows.back().maxDifference = MaxDifference(written, shipped);
            }
            if (pass.kind == core::PassKind::BlurY && fusedRow < rows.size())
                rows[fusedRow].maxDifference = MaxDifference(fusedOutput, shipped);
            runShipped(pass);  // the next pass reads what the shipped variant writes
        }

        // The floor study: depth in, one value out, per format, group shape and width.
        struct Copy {
            const char* name;
            Code code;
            const TestImage* input;
            const Image* out;
            uint32_t groupX, groupY, perThread;
            double bytesPerPixel;
        };
        const Copy copies[] = {
            {"D32 -> RGBA8, 32x8 (the benchmark's floor)", PROFILE_CODE(CopyDepth), &depth, &output,
             HBAO_LINEARIZE_GROUP_X, HBAO_LINEARIZE_GROUP_Y, 1, 8},
            {"D32 -> RGBA8, 16x16", PROFILE_CODE(CopyDepth_16x16), &depth, &output, 16, 16, 1, 8},
            {"R32F -> RGBA8, 16x16", PROFILE_CODE(CopyDepth_16x16), &colourDepth, &output, 16, 16,
             1, 8},
            {"D32 -> R32F, 16x16", PROFILE_CODE(CopyDepth_r32f), &depth, &outputR32, 16, 16, 1, 8},
            {"D32 -> R16F, 16x16", PROFILE_CODE(CopyDepth_r16f), &depth, &outputR16, 16, 16, 1, 6},
            {"D32 -> R8, 16x16", PROFILE_CODE(CopyDepth_r8), &depth, &outputR8, 16, 16, 1, 5},
            {"D32 -> RGBA8, 64x4", PROFILE_CODE(CopyDepth_64x4), &depth, &output, 64, 4, 1, 8},
            {"D32 -> RGBA8, 16x16, 4 pixels a thread", PROFILE_CODE(CopyDepth_4pt), &depth, &output,
             16, 16, 4, 8},
        };
        for (const Copy& c : copies) {
            core::SwitchValues sw = core::DefaultSwitchValues();
            VkPipeline p = prof.MakePipeline(std::string("floor / ") + c.name, c.code, sw, true);
            VkDescriptorBufferInfo u{ubo.buffer, 0, VK_WHOLE_SIZE};
            VkDescriptorImageInfo in{prof.sampler(), c.input->view,
                                     c.input == &depth ? VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL
                                                       : VK_IMAGE_LAYOUT_GENERAL};
            VkDescriptorImageInfo o{VK_NULL_HANDLE, c.out->view, VK_IMAGE_LAYOUT_GENERAL};
            std::vector<VkWriteDescriptorSet> writes = {
                {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, VK_NULL_HANDLE, 0, 0, 1,
                 VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, nullptr, &u, nullptr},
                {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, VK_NULL_HANDLE, 1, 0, 1,
                 VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &in, nullptr, nullptr},
                {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, VK_NULL_HANDLE, 7, 0, 1,
                 VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, &o, nullptr, nullptr}};
            const uint32_t gx = (w + c.groupX * c.perThread - 1) / (c.groupX * c.perThread);
            const uint32_t gy = (h + c.groupY - 1) / c.groupY;
            const double ms = prof.Time(warmup, frames, [&](VkCommandBuffer cb) {
                prof.Push(cb, p, writes);
                vkCmdDispatch(cb, gx, gy, 1);
            });
            rows.push_back(
                {size, "floor", c.name, ms, pixels * c.bytesPerPixel / (ms * 1e-3) * 1e-9});
        }
        if (!validation) {
            // The copy engine's own image copy, R32F to R32F: what the hardware reaches with no
            // shader at all. In GENERAL layout like every image here, which the validation
            // layer's performance checks flag, so not under --validation.
            const double ms = prof.Time(warmup, frames, [&](VkCommandBuffer cb) {
                VkImageCopy region{};
                region.srcSubresource =
                    region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                region.extent = {w, h, 1};
                vkCmdCopyImage(cb, colourDepth.image, VK_IMAGE_LAYOUT_GENERAL, outputR32.image,
                               VK_IMAGE_LAYOUT_GENERAL, 1, &region);
            });
            rows.push_back({size, "floor", "vkCmdCopyImage R32F -> R32F", ms,
                            pixels * 8 / (ms * 1e-3) * 1e-9});
        }
        {
            // The device's memory itself: a buffer copy of 256 MB, five times the largest L2 of
            // these GPUs, so that it reads and writes DRAM (bytes read plus bytes written).
            const VkDeviceSize bytes = VkDeviceSize{256} << 20;
            if (dramFrom == VK_NULL_HANDLE) {
                dramFrom = prof.MakeBuffer(bytes);
                dramTo = prof.MakeBuffer(bytes);
                d.Submit([&](VkCommandBuffer cb) {
                    vkCmdFillBuffer(cb, dramFrom, 0, bytes, 0x3f800000u);
                });
            }
            const double ms = prof.Time(warmup, std::min(frames, 20u), [&](VkCommandBuffer cb) {
                VkBufferCopy region{0, 0, bytes};
                vkCmdCopyBuffer(cb, dramFrom, dramTo, 1, &region);
            });
            rows.push_back({size, "floor", "vkCmdCopyBuffer 256 MB (DRAM)", ms,
                            2.0 * double(bytes) / (ms * 1e-3) * 1e-9});
        }
        if (statistics && !statisticsPrinted) {
            prof.PrintStatistics();
            statisticsPrinted = true;
        }
        d.Destroy(depth);
        d.Destroy(colourDepth);
        d.DestroyHostBuffer(ubo);
    }

    std::printf("\n%-10s %-16s %-46s %10s %8s %12s\n", "size", "pass", "variant", "median ms",
                "GB/s", "max |diff|");
    for (const Row& r : rows) {
        std::printf("%-10s %-16s %-46s %10.4f %8.0f ", r.size.c_str(), r.pass.c_str(),
                    r.variant.c_str(), r.ms, r.gbPerSecond);
        if (r.maxDifference >= 0.0)
            std::printf("%12.3g", r.maxDifference);
        else
            std::printf("%12s", "-");
        std::printf("%s\n", r.coverageDiffers > 0    ? "  coverage differs"
                            : r.coverageDiffers == 0 ? "  coverage same"
                                                     : "");
    }
    int failures = 0;
    if (validation) {
        for (const std::string& m : d.validationMessages()) {
            std::fprintf(stderr, "validation: %s\n", m.c_str());
            ++failures;
        }
    }
    if (check) {
        // A candidate must write what the shipped pass writes: exactly, except the fused blur,
        // whose x-blurred values stay FP32 in shared memory where the two passes round them to
        // the R16F target, which moves an 8-bit output by at most one step.
        for (const Row& r : rows) {
            if (r.variant.rfind("candidate", 0) != 0) continue;
            const double allowed = r.pass == "BlurXY" ? 1.0 / 255.0 + 1e-6 : 0.0;
            if (r.coverageDiffers > 0) {
                std::fprintf(stderr, "error: %s %s / %s counts another coverage\n", r.size.c_str(),
                             r.pass.c_str(), r.variant.c_str());
                ++failures;
            }
            if (!(r.maxDifference >= 0.0 && r.maxDifference <= allowed)) {
                std::fprintf(stderr, "error: %s %s / %s differs from the shipped pass by %g\n",
                             r.size.c_str(), r.pass.c_str(), r.variant.c_str(), r.maxDifference);
                ++failures;
            }
        }
    }
    FILE* f = std::fopen(json.c_str(), "w");
    if (f == nullptr) {
        std::fprintf(stderr, "error: cannot write %s\n", json.c_str());
        return 1;
    }
    std::fprintf(f, "{\n  \"device\": \"%s\",\n  \"rows\": [\n", d.deviceName().c_str());
    for (size_t i = 0; i < rows.size(); ++i)
        std::fprintf(f,
                     "    {\"size\": \"%s\", \"pass\": \"%s\", \"variant\": \"%s\", "
                     "\"median_ms\": %.6f, \"gb_per_s\": %.1f, \"max_difference\": %.6g, "
                     "\"coverage_differs\": %d}%s\n",
                     rows[i].size.c_str(), rows[i].pass.c_str(), rows[i].variant.c_str(),
                     rows[i].ms, rows[i].gbPerSecond, rows[i].maxDifference,
                     rows[i].coverageDiffers, i + 1 < rows.size() ? "," : "");
    std::fprintf(f, "  ]\n}\n");
    std::fclose(f);
    std::printf("wrote %s\n", json.c_str());
    return failures == 0 ? 0 : 1;
}

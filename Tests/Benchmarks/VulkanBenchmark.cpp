// GPU time per pass and in total (timestamp queries, median over many frames after warm-up) for
// the main configurations, with two baselines measured in the same run: classic HBAO (full
// resolution, per-pixel random rotation, same sample count) and a copy pass that only reads depth
// and writes the output. Prints a table and writes JSON. Not a test: figures only. "context MB" is
// all the GPU memory the context holds at that point, the targets of every size it keeps (up to
// TargetCache's kMaxSets) included; "size MB" the targets and tile buffer of that configuration's
// size alone.
#include <hbao/Vulkan.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "BenchmarkViews.h"
#include "ClassicHBAO.h"
#include "ComputeBaseline.h"
#include "CopyDepth.h"
#include "Core/FrameConstants.h"
#include "Core/FrameSetup.h"
#include "Core/TargetLayout.h"
#include "ProceduralScene.h"
#include "VulkanTestDevice.h"

namespace {

using hbao::testing::Median;
using hbao::testing::TestImage;
using hbao::testing::VulkanTestDevice;

struct Row {
    std::string size, config;
    double total = 0.0;
    std::map<std::string, double> passes;
    double memoryMB = 0.0;
    double targetsMB = 0.0;  // the targets of this configuration's size alone
};

// A baseline on the test device: records, submits and waits, returns each run's milliseconds.
struct Baseline {
    VulkanTestDevice& d;
    hbao::bench::ComputeBaseline pipeline;
    Baseline(VulkanTestDevice& device, const uint32_t* code, size_t bytes, uint32_t groupX,
             uint32_t groupY)
        : d(device),
          pipeline(device.device(), device.physicalDevice(), code, bytes, groupX, groupY) {}
    std::vector<double> Run(VkBuffer constants, const TestImage& depth, const TestImage& out,
                            uint32_t runs) {
        d.Submit([&](VkCommandBuffer cb) {
            pipeline.Record(cb, constants, sizeof(hbao::shader::HBAOFrameConstants), depth.view,
                            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, out.view, depth.width,
                            depth.height, runs);
        });
        return pipeline.Milliseconds();
    }
};

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"HBAO+ Vulkan benchmark: GPU time per pass against two baselines"};
    std::vector<std::string> sizes = {"1920x1080", "3840x2160"};
    int frames = 60, warmup = 10;
    std::string json = "vulkan_benchmark.json";
    app.add_option("--size", sizes, "WxH, repeatable");
    app.add_option("--frames", frames, "measured frames per configuration")
        ->check(CLI::Range(1, 10000));
    app.add_option("--warmup", warmup, "frames before measuring");
    app.add_option("--json", json, "where to write the figures");
    CLI11_PARSE(app, argc, argv);

    VulkanTestDevice d(false);
    if (!d.ok()) {
        std::fprintf(stderr, "error: %s\n", d.error().c_str());
        return 1;
    }
    std::printf("device: %s\n", d.deviceName().c_str());
    hbao::vk::ContextCreateInfo info;
    info.instance = d.instance();
    info.physicalDevice = d.physicalDevice();
    info.device = d.device();
    info.queueFamilyIndex = d.queueFamily();
    info.enableTimestamps = true;
    info.maxCallsInFlight = static_cast<uint32_t>(warmup + frames);  // one slot per frame
    hbao::vk::Context* context = nullptr;
    hbao::Result r = hbao::vk::CreateContext(info, &context);
    if (!r) {
        std::fprintf(stderr, "error: CreateContext: %s\n", r.detail);
        return 1;
    }
    // Classic HBAO in HBAO+'s full-resolution groups; the copy in LinearizeDepth's
    // (CopyDepth.comp).
    Baseline classic(d, kSpirv_ClassicHBAO, sizeof(kSpirv_ClassicHBAO), HBAO_GROUP_SIZE,
                     HBAO_GROUP_SIZE);
    Baseline copy(d, kSpirv_CopyDepth, sizeof(kSpirv_CopyDepth), HBAO_LINEARIZE_GROUP_X,
                  HBAO_LINEARIZE_GROUP_Y);

    // A host-visible uniform buffer for the baselines' constants.
    VulkanTestDevice::HelperBuffer ubo = d.CreateHostBuffer(
        sizeof(hbao::shader::HBAOFrameConstants), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);

    std::vector<Row> rows;
    for (const std::string& size : sizes) {
        uint32_t w = 0, h = 0;
        if (!hbao::testing::ParseBenchmarkSize(size, &w, &h)) return 2;
        for (const hbao::testing::BenchmarkView& v : hbao::testing::kBenchmarkViews) {
            hbao::scenes::Camera camera;
            const auto scene =
                hbao::testing::RenderBenchmarkView(v, hbao::scenes::Convention::D3D, w, h, &camera);
            TestImage depth = d.CreateImage(VK_FORMAT_D32_SFLOAT, w, h, VK_IMAGE_USAGE_SAMPLED_BIT);
            d.Upload(depth, scene.hardwareDepth.texels.data(),
                     scene.hardwareDepth.texels.size() * 4,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
            TestImage second =
                d.CreateImage(VK_FORMAT_D32_SFLOAT, w, h, VK_IMAGE_USAGE_SAMPLED_BIT);
            d.Upload(second, scene.secondHardwareDepth.texels.data(),
                     scene.secondHardwareDepth.texels.size() * 4,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
            TestImage out =
                d.CreateImage(VK_FORMAT_R8G8B8A8_UNORM, w, h, VK_IMAGE_USAGE_STORAGE_BIT);
            const float clear[4] = {1, 1, 1, 1};
            d.Clear(out, clear, VK_IMAGE_LAYOUT_GENERAL);

            hbao::vk::InputData input;
            input.depth.projection = hbao::scenes::ToProjection(camera);
            input.depthTexture = {depth.image,
                                  depth.view,
                                  VK_FORMAT_D32_SFLOAT,
                                  VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                  {w, h, 1}};
            hbao::vk::OutputData output;
            output.target = {
                out.image, out.view, VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_LAYOUT_GENERAL, {w, h, 1}};

            const std::vector<hbao::testing::BenchmarkConfig> configs =
                hbao::testing::BenchmarkConfigs(v);
            for (const hbao::testing::BenchmarkConfig& c : configs) {
                input.secondDepthTexture =
                    c.dualLayer ? hbao::vk::Texture{second.image,
                                                    second.view,
                                                    VK_FORMAT_D32_SFLOAT,
                                                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                                    {w, h, 1}}
                                : hbao::vk::Texture{};
                output.desc.blendMode = c.blendMode;
                // Warm up for at least 0.3 s of wall time: after the CPU ray cast the GPU has
                // been idle and its clocks take a while to come back up.
                const auto warmStart = std::chrono::steady_clock::now();
                do {
                    d.Submit([&](VkCommandBuffer cb) {
                        for (int f = 0; f < warmup && r; ++f)
                            r = context->RenderAO(cb, input, c.parameters, output);
                    });
                } while (r && std::chrono::steady_clock::now() - warmStart <
                                  std::chrono::milliseconds(300));
                // All frames back to back in one submission, so the GPU stays busy and clocked
                // up as in a game; each call's timestamps are read afterwards.
                const uint64_t firstCall = context->GetStatistics().renderCalls;
                d.Submit([&](VkCommandBuffer cb) {
                    for (int f = 0; f < warmup + frames && r; ++f)
                        r = context->RenderAO(cb, input, c.parameters, output);
                });
                if (!r) {
                    std::fprintf(stderr, "error: RenderAO: %s\n", r.detail);
                    return 1;
                }
                std::vector<double> totals;
                std::map<std::string, std::vector<double>> passes;
                for (int f = warmup; f < warmup + frames; ++f) {
                    hbao::PassTimings t;
                    context->GetCallTimings(firstCall + static_cast<uint64_t>(f), &t);
                    if (!t.valid) continue;
                    totals.push_back(t.totalMilliseconds);
                    for (uint32_t i = 0; i < t.count; ++i)
                        passes[t.passes[i].pass].push_back(t.passes[i].milliseconds);
                }
                hbao::core::FrameDesc frame;
                frame.depth = input.depth;
                frame.depthTexture = frame.outputTexture = {w, h, 1};
                frame.hasSecondDepth = c.dualLayer;
                frame.secondDepthTexture = {w, h, 1};
                hbao::core::FrameSetup setup;
                hbao::core::PrepareFrame(frame, c.parameters, &setup);
                const double targetBytes =
                    double(hbao::core::BuildTargetLayout(setup.plan).totalBytes) +
                    2.0 * 4.0 * setup.plan.tileCount;
                Row row{size,
                        std::string(v.name) + "/" + c.name,
                        Median(totals),
                        {},
                        double(context->GetAllocatedGpuMemoryBytes()) / (1024.0 * 1024.0),
                        targetBytes / (1024.0 * 1024.0)};
                for (auto& [name, values] : passes)
                    row.passes[name] = Median(values);
                rows.push_back(row);
            }
            if (std::string(v.name) == "courtyard") {
                hbao::core::FrameDesc frame;
                frame.depth = input.depth;
                frame.depthTexture = frame.outputTexture = {w, h, 1};
                hbao::core::FrameSetup setup;
                hbao::core::PrepareFrame(frame, configs.front().parameters, &setup);
                hbao::core::BuildFrameConstants(
                    setup, frame.output,
                    static_cast<hbao::shader::HBAOFrameConstants*>(ubo.mapped));
                for (auto [name, baseline] :
                     {std::pair{"classic-hbao-steps4", &classic}, {"copy-floor", &copy}}) {
                    const auto warmStart = std::chrono::steady_clock::now();
                    while (std::chrono::steady_clock::now() - warmStart <
                           std::chrono::milliseconds(300))
                        baseline->Run(ubo.buffer, depth, out, static_cast<uint32_t>(warmup));
                    std::vector<double> all = baseline->Run(ubo.buffer, depth, out,
                                                            static_cast<uint32_t>(warmup + frames));
                    std::vector<double> times(
                        all.begin() + std::min<size_t>(all.size(), size_t(warmup)), all.end());
                    rows.push_back(
                        {size, std::string("courtyard/") + name, Median(times), {}, 0.0});
                }
            }
            d.Destroy(depth);
            d.Destroy(second);
            d.Destroy(out);
        }
    }

    std::printf("\n%-10s %-40s %10s %10s %10s   per pass (ms)\n", "size", "configuration",
                "total ms", "context MB", "size MB");
    for (const Row& row : rows) {
        std::printf("%-10s %-40s %10.4f %10.1f %10.1f  ", row.size.c_str(), row.config.c_str(),
                    row.total, row.memoryMB, row.targetsMB);
        for (const auto& [name, ms] : row.passes)
            std::printf(" %s %.4f", name.c_str(), ms);
        std::printf("\n");
    }
    FILE* f = std::fopen(json.c_str(), "w");
    if (f == nullptr) {
        std::fprintf(stderr, "error: cannot write %s\n", json.c_str());
        return 1;
    }
    std::fprintf(f, "{\n  \"device\": \"%s\",\n  \"frames\": %d,\n  \"rows\": [\n",
                 d.deviceName().c_str(), frames);
    for (size_t i = 0; i < rows.size(); ++i) {
        const Row& row = rows[i];
        std::fprintf(f,
                     "    {\"size\": \"%s\", \"config\": \"%s\", \"median_total_ms\": %.6f, "
                     "\"memory_mb\": %.2f, \"size_memory_mb\": %.2f, \"passes\": {",
                     row.size.c_str(), row.config.c_str(), row.total, row.memoryMB, row.targetsMB);
        size_t k = 0;
        for (const auto& [name, ms] : row.passes)
            std::fprintf(f, "%s\"%s\": %.6f", k++ ? ", " : "", name.c_str(), ms);
        std::fprintf(f, "}}%s\n", i + 1 < rows.size() ? "," : "");
    }
    std::fprintf(f, "  ]\n}\n");
    std::fclose(f);
    std::printf("wrote %s\n", json.c_str());
    d.DestroyHostBuffer(ubo);
    context->Release();
    return 0;
}

// "Skip what a scene does not need", measured: GPU time against the sky fraction of the view,
// the cost of each optional feature when on and when off, and the CPU time of a steady-state
// RenderAO call with the allocations it makes. Figures, not a test; each comparison is with a
// baseline measured in the same run. Writes JSON.
//
// Sky fraction: the 0 %-sky courtyard view with its top rows replaced by sky (the far plane), so
// the covered part is the same pixels in every row of the table and only the fraction changes.
// "Off" for a feature means disabled with its other parameters at non-default values: a disabled
// feature must cost nothing however it is configured. The same default configuration is measured
// twice (first and last) to show the noise between two identical measurements.
#include <hbao/Vulkan.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "AllocationCounter.h"
#include "BenchmarkViews.h"
#include "ProceduralScene.h"
#include "VulkanTestDevice.h"

namespace {

using hbao::testing::Median;
using hbao::testing::TestImage;
using hbao::testing::VulkanTestDevice;

struct Timing {
    double total = 0.0;
    std::map<std::string, double> passes;
    double AOPasses() const {  // everything after the depth pass (which classifies the tiles)
        double sum = 0.0;
        for (const auto& [name, ms] : passes)
            if (name != "LinearizeDepth") sum += ms;
        return sum;
    }
};

struct Bench {
    VulkanTestDevice& d;
    hbao::vk::Context* context;
    int warmup, frames;

    // Median GPU time of `frames` calls recorded back to back after >= 0.3 s of warm-up.
    Timing Measure(const hbao::vk::InputData& input, const hbao::Parameters& p,
                   const hbao::vk::OutputData& output) {
        hbao::Result r;
        const auto warmStart = std::chrono::steady_clock::now();
        do {
            d.Submit([&](VkCommandBuffer cb) {
                for (int f = 0; f < warmup && r; ++f)
                    r = context->RenderAO(cb, input, p, output);
            });
        } while (r &&
                 std::chrono::steady_clock::now() - warmStart < std::chrono::milliseconds(300));
        const uint64_t first = context->GetStatistics().renderCalls;
        d.Submit([&](VkCommandBuffer cb) {
            for (int f = 0; f < frames && r; ++f)
                r = context->RenderAO(cb, input, p, output);
        });
        if (!r) {
            std::fprintf(stderr, "error: RenderAO: %s\n", r.detail);
            std::exit(1);
        }
        std::vector<double> totals;
        std::map<std::string, std::vector<double>> passes;
        for (int f = 0; f < frames; ++f) {
            hbao::PassTimings t;
            context->GetCallTimings(first + static_cast<uint64_t>(f), &t);
            if (!t.valid) continue;
            totals.push_back(t.totalMilliseconds);
            for (uint32_t i = 0; i < t.count; ++i)
                passes[t.passes[i].pass].push_back(t.passes[i].milliseconds);
        }
        Timing timing;
        timing.total = Median(totals);
        for (auto& [name, values] : passes)
            timing.passes[name] = Median(values);
        return timing;
    }
};

hbao::vk::Texture AsTexture(const TestImage& image, VkFormat format, VkImageLayout layout) {
    return {image.image, image.view, format, layout, {image.width, image.height, 1}};
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"HBAO+ skip benchmark: sky fraction, optional features, RenderAO CPU time"};
    std::string size = "1920x1080", json = "skip_benchmark.json";
    int frames = 60, warmup = 10, cpuCalls = 2000;
    app.add_option("--size", size, "WxH");
    app.add_option("--frames", frames, "measured frames per configuration")
        ->check(CLI::Range(1, 10000));
    app.add_option("--warmup", warmup, "frames per warm-up batch");
    app.add_option("--cpu-calls", cpuCalls, "RenderAO calls timed on the CPU");
    app.add_option("--json", json, "where to write the figures");
    CLI11_PARSE(app, argc, argv);
    uint32_t w = 0, h = 0;
    if (std::sscanf(size.c_str(), "%ux%u", &w, &h) != 2 || w == 0 || h == 0) {
        std::fprintf(stderr, "error: --size %s: expected WxH\n", size.c_str());
        return 2;
    }

    VulkanTestDevice d(false);
    if (!d.ok()) {
        std::fprintf(stderr, "error: %s\n", d.error().c_str());
        return 1;
    }
    std::printf("device: %s, %ux%u\n", d.deviceName().c_str(), w, h);
    hbao::vk::ContextCreateInfo info;
    info.instance = d.instance();
    info.physicalDevice = d.physicalDevice();
    info.device = d.device();
    info.queueFamilyIndex = d.queueFamily();
    info.enableTimestamps = true;
    info.maxCallsInFlight = static_cast<uint32_t>(std::max(warmup, frames));
    hbao::vk::Context* context = nullptr;
    if (hbao::Result r = hbao::vk::CreateContext(info, &context); !r) {
        std::fprintf(stderr, "error: CreateContext: %s\n", r.detail);
        return 1;
    }
    Bench bench{d, context, warmup, frames};

    // The fully covered courtyard view (the Vulkan benchmark's "0%sky").
    const auto camera = hbao::scenes::LookAt(hbao::scenes::Convention::D3D, {0, 8, -2}, {0, 0, 4},
                                             60, double(w) / h, 0.1, 200);
    std::printf("ray-casting the covered view...\n");
    std::fflush(stdout);
    const auto scene =
        hbao::scenes::Render(hbao::scenes::Courtyard(), camera, {w, h, 1, 0.0f, 1.0f});
    TestImage depth = d.CreateImage(VK_FORMAT_D32_SFLOAT, w, h, VK_IMAGE_USAGE_SAMPLED_BIT);
    TestImage second = d.CreateImage(VK_FORMAT_D32_SFLOAT, w, h, VK_IMAGE_USAGE_SAMPLED_BIT);
    d.Upload(second, scene.secondHardwareDepth.texels.data(), size_t{w} * h * 4,
             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    TestImage normals =
        d.CreateImage(VK_FORMAT_R32G32B32A32_SFLOAT, w, h, VK_IMAGE_USAGE_SAMPLED_BIT);
    d.Upload(normals, scene.worldNormals.texels.data(), size_t{w} * h * 16,
             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    TestImage out = d.CreateImage(VK_FORMAT_R8G8B8A8_UNORM, w, h, VK_IMAGE_USAGE_STORAGE_BIT);
    const float white[4] = {1, 1, 1, 1};
    d.Clear(out, white, VK_IMAGE_LAYOUT_GENERAL);

    hbao::vk::InputData input;
    input.depth.projection = hbao::scenes::ToProjection(camera);
    input.depthTexture =
        AsTexture(depth, VK_FORMAT_D32_SFLOAT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    hbao::vk::OutputData output;
    output.target = AsTexture(out, VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_LAYOUT_GENERAL);
    hbao::Parameters base;
    base.radius = 2.0f;

    FILE* f = std::fopen(json.c_str(), "w");
    if (f == nullptr) {
        std::fprintf(stderr, "error: cannot write %s\n", json.c_str());
        return 1;
    }
    std::fprintf(f, "{\n  \"device\": \"%s\",\n  \"size\": \"%s\",\n  \"frames\": %d,\n",
                 d.deviceName().c_str(), size.c_str(), frames);

    // 1. Sky fraction: the top rows become the far plane (1 in this standard-depth view).
    std::printf("\n%-10s %10s %10s %12s %12s    %s\n", "sky", "total ms", "AO ms", "total ratio",
                "AO ratio", "median ms of each pass");
    std::fprintf(f, "  \"sky_fraction\": [\n");
    Timing covered;
    const double fractions[] = {0.0, 0.25, 0.5, 0.75, 1.0};
    for (size_t i = 0; i < std::size(fractions); ++i) {
        std::vector<float> texels = scene.hardwareDepth.texels;
        const size_t skyRows = static_cast<size_t>(fractions[i] * h + 0.5);
        std::fill(texels.begin(), texels.begin() + static_cast<long>(skyRows * w), 1.0f);
        d.Upload(depth, texels.data(), texels.size() * 4, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        const Timing t = bench.Measure(input, base, output);
        if (i == 0) covered = t;
        const double ratio = t.total / covered.total, aoRatio = t.AOPasses() / covered.AOPasses();
        std::printf("%9.0f%% %10.4f %10.4f %12.3f %12.3f   ", 100.0 * fractions[i], t.total,
                    t.AOPasses(), ratio, aoRatio);
        // Each pass's median, so a fixed cost that does not fall with the sky shows where it is.
        std::string passes;
        for (const auto& [name, ms] : t.passes) {
            std::printf(" %s %.4f", name.c_str(), ms);
            passes += (passes.empty() ? "" : ", ") + ("\"" + name + "\": ") + std::to_string(ms);
        }
        std::printf("\n");
        std::fprintf(f,
                     "    {\"sky\": %.2f, \"total_ms\": %.6f, \"ao_passes_ms\": %.6f, "
                     "\"total_ratio\": %.4f, \"ao_ratio\": %.4f, \"passes_ms\": {%s}}%s\n",
                     fractions[i], t.total, t.AOPasses(), ratio, aoRatio, passes.c_str(),
                     i + 1 < std::size(fractions) ? "," : "");
    }
    std::fprintf(f, "  ],\n");
    d.Upload(depth, scene.hardwareDepth.texels.data(), size_t{w} * h * 4,
             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);

    // 2. Each optional feature on, and off with its parameters set.
    struct Feature {
        const char* name;
        std::function<void(hbao::Parameters&, hbao::vk::InputData&)> on, offButConfigured;
    };
    const hbao::vk::Texture secondTexture =
        AsTexture(second, VK_FORMAT_D32_SFLOAT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    const hbao::vk::Texture normalTexture =
        AsTexture(normals, VK_FORMAT_R32G32B32A32_SFLOAT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    const hbao::Matrix4 worldToView = hbao::scenes::ToMatrix4(camera.view);
    const Feature features[] = {
        {"blur", [](hbao::Parameters& p, hbao::vk::InputData&) { p.blur.enable = true; },
         [](hbao::Parameters& p, hbao::vk::InputData&) {
             p.blur.enable = false;
             p.blur.sharpness = 2.0f;
         }},
        {"steps8",
         [](hbao::Parameters& p, hbao::vk::InputData&) { p.stepCount = hbao::StepCount::Eight; },
         [](hbao::Parameters&, hbao::vk::InputData&) {}},
        {"fp32-storage",
         [](hbao::Parameters& p, hbao::vk::InputData&) {
             p.depthStorage = hbao::DepthStorage::FP32;
         },
         [](hbao::Parameters&, hbao::vk::InputData&) {}},
        {"dual-layer",
         [&](hbao::Parameters& p, hbao::vk::InputData& in) {
             p.enableDualLayerAO = true;
             in.secondDepthTexture = secondTexture;
         },
         [&](hbao::Parameters& p, hbao::vk::InputData& in) {
             p.enableDualLayerAO = false;
             in.secondDepthTexture = secondTexture;  // given, but not asked for
         }},
        {"input-normals",
         [&](hbao::Parameters&, hbao::vk::InputData& in) {
             in.normals.enable = true;
             in.normals.worldToView = worldToView;
             in.normals.decodeScale = 2.0f;
             in.normals.decodeBias = -1.0f;
             in.normalTexture = normalTexture;
         },
         [&](hbao::Parameters&, hbao::vk::InputData& in) {
             in.normals.enable = false;
             in.normalTexture = normalTexture;
         }},
        {"foreground-ao",
         [](hbao::Parameters& p, hbao::vk::InputData&) {
             p.foregroundAO = {true, 5.0f};
         },
         [](hbao::Parameters& p, hbao::vk::InputData&) {
             p.foregroundAO = {false, 5.0f};
         }},
        {"background-ao",
         [](hbao::Parameters& p, hbao::vk::InputData&) {
             p.backgroundAO = {true, 20.0f};
         },
         [](hbao::Parameters& p, hbao::vk::InputData&) {
             p.backgroundAO = {false, 20.0f};
         }},
        {"depth-threshold",
         [](hbao::Parameters& p, hbao::vk::InputData&) {
             p.depthThreshold = {true, 12.0f, 4.0f};
         },
         [](hbao::Parameters& p, hbao::vk::InputData&) {
             p.depthThreshold = {false, 12.0f, 4.0f};
         }},
        {"sharpness-profile",
         [](hbao::Parameters& p, hbao::vk::InputData&) {
             p.blur.sharpnessProfile = {true, 8.0f, 2.0f, 20.0f};
         },
         [](hbao::Parameters& p, hbao::vk::InputData&) {
             p.blur.sharpnessProfile = {false, 8.0f, 2.0f, 20.0f};
         }},
        {"clamp-border",
         [](hbao::Parameters& p, hbao::vk::InputData&) {
             p.depthClampMode = hbao::DepthClampMode::ClampToBorder;
         },
         [](hbao::Parameters&, hbao::vk::InputData&) {}},
    };
    const Timing defaultFirst = bench.Measure(input, base, output);
    std::printf("\n%-18s %10s %10s %10s %12s\n", "feature", "on ms", "off ms", "on/default",
                "off/default");
    std::fprintf(f, "  \"features\": [\n");
    for (size_t i = 0; i < std::size(features); ++i) {
        hbao::Parameters pOn = base, pOff = base;
        hbao::vk::InputData inOn = input, inOff = input;
        features[i].on(pOn, inOn);
        features[i].offButConfigured(pOff, inOff);
        // The blur is on by default: its "on" is the default, "off" removes two passes.
        const Timing on = bench.Measure(inOn, pOn, output);
        const Timing off = bench.Measure(inOff, pOff, output);
        std::printf("%-18s %10.4f %10.4f %10.3f %12.3f\n", features[i].name, on.total, off.total,
                    on.total / defaultFirst.total, off.total / defaultFirst.total);
        std::fprintf(f,
                     "    {\"feature\": \"%s\", \"on_ms\": %.6f, \"off_ms\": %.6f, "
                     "\"on_over_default\": %.4f, \"off_over_default\": %.4f}%s\n",
                     features[i].name, on.total, off.total, on.total / defaultFirst.total,
                     off.total / defaultFirst.total, i + 1 < std::size(features) ? "," : "");
    }
    const Timing defaultLast = bench.Measure(input, base, output);
    std::printf("%-18s %10.4f %10.4f %10s %12.3f   (A/A: the same config, first and last)\n",
                "default", defaultFirst.total, defaultLast.total, "",
                defaultLast.total / defaultFirst.total);
    std::fprintf(f, "  ],\n  \"default_first_ms\": %.6f,\n  \"default_last_ms\": %.6f,\n",
                 defaultFirst.total, defaultLast.total);

    // 3. CPU time of one RenderAO call in steady state, and its allocations.
    std::vector<double> micros;
    micros.reserve(static_cast<size_t>(cpuCalls));
    size_t allocations = 0;
    hbao::Result r;
    const int batch = std::max(1, std::min(cpuCalls, frames));
    for (int done = 0; done < cpuCalls && r; done += batch) {
        d.Submit([&](VkCommandBuffer cb) {
            hbao::testing::StartCountingAllocations();
            // Exactly cpuCalls in all: one more would grow `micros` while counting.
            for (int i = 0; i < batch && done + i < cpuCalls && r; ++i) {
                const auto t0 = std::chrono::steady_clock::now();
                r = context->RenderAO(cb, input, base, output);
                const auto t1 = std::chrono::steady_clock::now();
                micros.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
            }
            allocations += hbao::testing::StopCountingAllocations();
        });
    }
    std::sort(micros.begin(), micros.end());
    const double medianUs = micros.empty() ? 0.0 : micros[micros.size() / 2];
    const double p99Us = micros.empty() ? 0.0 : micros[micros.size() * 99 / 100];
    std::printf(
        "\nRenderAO CPU time, %zu steady-state calls: median %.2f us, p99 %.2f us, "
        "%zu allocations\n",
        micros.size(), medianUs, p99Us, allocations);
    std::fprintf(f,
                 "  \"render_ao_cpu\": {\"calls\": %zu, \"median_us\": %.3f, \"p99_us\": %.3f, "
                 "\"allocations\": %zu}\n}\n",
                 micros.size(), medianUs, p99Us, allocations);
    std::fclose(f);
    std::printf("wrote %s\n", json.c_str());

    for (TestImage* image : {&depth, &second, &normals, &out})
        d.Destroy(*image);
    context->Release();
    return 0;
}

// The Vulkan benchmark's twin on D3D12 (Tests/Benchmarks/VulkanBenchmark.cpp): GPU time per pass
// and in total (the D3D12 context's timestamps, GetCallTimings), median over many frames after
// warm-up, for the same configurations over the same procedural scene and cameras (in the D3D
// convention), on native D3D12 from libvkd3d-utils over whatever Vulkan driver the loader gives
// (lavapipe here). As there, each configuration warms up for at least 0.3 s of wall time (after
// the CPU ray cast a GPU sits at idle clocks), then its frames are recorded back to back into one
// command list and submitted once, so the GPU stays busy and clocked up; "wall ms" is that
// submission's elapsed CPU time, recording and wait included, per frame. Not a test: figures only
// (a smoke run is registered as one).
#include <hbao/D3D12.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "BenchmarkViews.h"
#include "D3D12TestDevice.h"
#include "ProceduralScene.h"

namespace {

using hbao::testing::D3D12TestDevice;
using hbao::testing::D3D12TestTexture;
namespace d3d12 = hbao::d3d12;

struct Figures {
    double totalMs = 0.0, wallMs = 0.0;
    std::vector<std::pair<std::string, double>> passes;  // median ms of each pass
};

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"HBAO+ D3D12 benchmark (vkd3d)"};
    std::vector<std::string> sizes;
    uint32_t frames = 50, warmup = 5;
    std::string blur = "two";
    app.add_option("--size", sizes, "WxH, repeatable")->default_val("640x360");
    app.add_option("--frames", frames, "measured frames")->check(CLI::Range(1, 1000));
    app.add_option("--warmup", warmup, "frames before measuring")->check(CLI::Range(0, 100));
    app.add_option("--blur-passes", blur,
                   "two (the plan Vulkan's Auto takes on a CPU device) or fused")
        ->check(CLI::IsMember({"two", "fused"}));
    std::string inputState = "depth-read";
    app.add_option("--input-state", inputState,
                   "the depth inputs' declared state: depth-read (DEPTH_READ | "
                   "NON_PIXEL_SHADER_RESOURCE, as after a depth pass, which the context moves to "
                   "NON_PIXEL_SHADER_RESOURCE and back each call) or shader-resource "
                   "(NON_PIXEL_SHADER_RESOURCE alone: no transition)")
        ->check(CLI::IsMember({"depth-read", "shader-resource"}));
    CLI11_PARSE(app, argc, argv);
    if (sizes.empty()) sizes.push_back("640x360");

    D3D12TestDevice d(false);
    if (!d.ok()) {
        std::fprintf(stderr, "error: %s\n", d.error().c_str());
        return 1;
    }
    try {
        // Every frame of a configuration is in flight at once (one submission).
        const hbao::testing::D3D12LentHeaps heaps(d.Device(), warmup + frames);
        d3d12::ContextCreateInfo info = heaps.Info();
        info.enableTimestamps = true;
        info.timestampQueue = d.Queue();
        info.blurPasses = blur == "fused" ? hbao::BlurPasses::Fused : hbao::BlurPasses::Two;
        d3d12::Context* context = nullptr;
        const hbao::Result made = d3d12::CreateContext(info, &context);
        if (!made) {
            std::fprintf(stderr, "error: CreateContext: %s\n", made.detail);
            return 1;
        }
        std::printf("device: %s; blur: %s; input state: %s\n", D3D12TestDevice::Runtime(),
                    blur.c_str(), inputState.c_str());
        std::vector<std::string> table;
        for (const std::string& size : sizes) {
            uint32_t w = 0, h = 0;
            if (!hbao::testing::ParseBenchmarkSize(size, &w, &h)) return 2;
            for (const hbao::testing::BenchmarkView& view : hbao::testing::kBenchmarkViews) {
                hbao::scenes::Camera camera;
                const auto scene = hbao::testing::RenderBenchmarkView(
                    view, hbao::scenes::Convention::D3D, w, h, &camera);
                D3D12TestTexture depth =
                    d.MakeTexture(DXGI_FORMAT_D32_FLOAT, w, h, 1, 1, D3D12_RESOURCE_FLAG_NONE);
                d.Upload(depth, scene.hardwareDepth.texels.data());
                D3D12TestTexture second =
                    d.MakeTexture(DXGI_FORMAT_D32_FLOAT, w, h, 1, 1, D3D12_RESOURCE_FLAG_NONE);
                d.Upload(second, scene.secondHardwareDepth.texels.data());
                const auto readable = inputState == "depth-read"
                                          ? D3D12_RESOURCE_STATE_DEPTH_READ |
                                                D3D12_RESOURCE_STATE_NON_PIXEL_SHADER_RESOURCE
                                          : D3D12_RESOURCE_STATE_NON_PIXEL_SHADER_RESOURCE;
                d.Transition(depth, readable);
                d.Transition(second, readable);
                D3D12TestTexture output =
                    d.MakeTexture(DXGI_FORMAT_R8G8B8A8_UNORM, w, h, 1, 1,
                                  D3D12_RESOURCE_FLAG_ALLOW_UNORDERED_ACCESS |
                                      D3D12_RESOURCE_FLAG_ALLOW_RENDER_TARGET);
                const float white[4] = {1, 1, 1, 1};
                d.Clear(output, white);
                for (const hbao::testing::BenchmarkConfig& config :
                     hbao::testing::BenchmarkConfigs(view)) {
                    d3d12::InputData input;
                    input.depth.projection = hbao::scenes::ToProjection(camera);
                    input.depthTexture = {depth.resource.Get(), {}, depth.state, {w, h, 1}};
                    if (config.dualLayer)
                        input.secondDepthTexture = {
                            second.resource.Get(), {}, second.state, {w, h, 1}};
                    d3d12::OutputData out;
                    out.desc.blendMode = config.blendMode;
                    out.target.resource = output.resource.Get();
                    out.target.state = output.state;
                    out.target.info = {w, h, 1};
                    hbao::Result r;
                    const auto warmStart = std::chrono::steady_clock::now();
                    do {
                        for (uint32_t frame = 0; frame < std::max(warmup, 1u) && r; ++frame)
                            r = context->RenderAO(d.List(), input, config.parameters, out);
                        d.Submit();
                    } while (r && std::chrono::steady_clock::now() - warmStart <
                                      std::chrono::milliseconds(300));
                    const uint64_t firstCall = context->GetStatistics().renderCalls;
                    const auto start = std::chrono::steady_clock::now();
                    for (uint32_t frame = 0; frame < warmup + frames && r; ++frame)
                        r = context->RenderAO(d.List(), input, config.parameters, out);
                    d.Submit();
                    const double wall = std::chrono::duration<double, std::milli>(
                                            std::chrono::steady_clock::now() - start)
                                            .count() /
                                        double(warmup + frames);
                    if (!r) {
                        std::fprintf(stderr, "error: %s %s: %s\n", view.name, config.name,
                                     r.detail);
                        return 1;
                    }
                    hbao::testing::TimedFrames timed;
                    for (uint32_t frame = warmup; frame < warmup + frames; ++frame) {
                        hbao::PassTimings t;
                        const hbao::Result got = context->GetCallTimings(firstCall + frame, &t);
                        if (!got || !t.valid) {
                            std::fprintf(stderr, "error: no timings for %s %s\n", view.name,
                                         config.name);
                            return 1;
                        }
                        timed.Add(t);
                    }
                    table.push_back(
                        timed.Row(size, std::string(view.name) + "/" + config.name, wall));
                }
            }
        }
        std::printf("\n%-10s %-34s %9s %9s   %s\n", "size", "configuration", "total ms", "wall ms",
                    "per pass (ms)");
        for (const std::string& row : table)
            std::printf("%s\n", row.c_str());
        context->Release();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
    return 0;
}

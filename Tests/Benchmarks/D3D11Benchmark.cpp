// The Vulkan benchmark's twin on D3D11 (Tests/Benchmarks/VulkanBenchmark.cpp, D3D12Benchmark.cpp):
// GPU time per pass and in total (the D3D11 context's timestamps, GetCallTimings), median over
// many frames after warm-up, for the same configurations over the same procedural scene and
// cameras (in the D3D convention), under wine on whichever d3d11.dll it loads (wined3d, or DXVK
// beside the executable). As there, each configuration warms up for at least 0.3 s of wall time,
// then its frames run back to back and are flushed once; "wall ms" is that run's elapsed CPU
// time per frame, until every frame's timestamps are back. A Windows executable (Tests/Windows);
// not a test: figures only (a smoke run is registered as one).
#include <hbao/D3D11.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "BenchmarkViews.h"
#include "D3D11TestDevice.h"
#include "ProceduralScene.h"

namespace {

using hbao::testing::D3D11TestDevice;
using hbao::testing::D3D11TestTexture;
namespace d3d11 = hbao::d3d11;

int Usage() {
    std::fprintf(stderr,
                 "usage: hbao_d3d11_benchmark [--size WxH]... [--frames N (1-1000)] "
                 "[--warmup N (0-100)]\n");
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> sizes;
    long frames = 50, warmup = 5;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (i + 1 >= argc) return Usage();
        if (a == "--size") {
            sizes.push_back(argv[++i]);
        } else if (a == "--frames") {
            frames = std::strtol(argv[++i], nullptr, 10);
            if (frames < 1 || frames > 1000) return Usage();
        } else if (a == "--warmup") {
            warmup = std::strtol(argv[++i], nullptr, 10);
            if (warmup < 0 || warmup > 100) return Usage();
        } else {
            return Usage();
        }
    }
    if (sizes.empty()) sizes.push_back("640x360");
    const uint32_t measured = static_cast<uint32_t>(frames), before = static_cast<uint32_t>(warmup);

    D3D11TestDevice d;
    if (!d.ok()) {
        std::fprintf(stderr, "error: %s\n", d.error().c_str());
        return 1;
    }
    try {
        d3d11::ContextCreateInfo info;
        info.device = d.Device();
        info.enableTimestamps = true;
        // Every frame of a configuration is in flight at once (one flush); the blur in two
        // passes, as Vulkan's BlurPasses::Auto takes on a CPU device.
        info.maxCallsInFlight = before + measured;
        info.blurPasses = hbao::BlurPasses::Two;
        d3d11::Context* context = nullptr;
        const hbao::Result made = d3d11::CreateContext(info, &context);
        if (!made) {
            std::fprintf(stderr, "error: CreateContext: %s\n", made.detail);
            return 1;
        }
        std::printf("device: %s; blur: two\n", d.Describe().c_str());
        ID3D11DeviceContext* c = d.Context();
        std::vector<std::string> table;
        for (const std::string& size : sizes) {
            uint32_t w = 0, h = 0;
            if (!hbao::testing::ParseBenchmarkSize(size, &w, &h)) return 2;
            for (const hbao::testing::BenchmarkView& view : hbao::testing::kBenchmarkViews) {
                hbao::scenes::Camera camera;
                const auto scene = hbao::testing::RenderBenchmarkView(
                    view, hbao::scenes::Convention::D3D, w, h, &camera);
                D3D11TestTexture depth = d.MakeDepth(w, h, scene.hardwareDepth.texels.data());
                D3D11TestTexture second =
                    d.MakeDepth(w, h, scene.secondHardwareDepth.texels.data());
                D3D11TestTexture output =
                    d.MakeRenderTarget(DXGI_FORMAT_R8G8B8A8_UNORM, w, h, 1, true);
                const float white[4] = {1, 1, 1, 1};
                d.Clear(output, white);
                for (const hbao::testing::BenchmarkConfig& config :
                     hbao::testing::BenchmarkConfigs(view)) {
                    d3d11::InputData input;
                    input.depth.projection = hbao::scenes::ToProjection(camera);
                    input.depthTexture = {depth.shaderResourceView.Get(), {w, h, 1}};
                    if (config.dualLayer)
                        input.secondDepthTexture = {second.shaderResourceView.Get(), {w, h, 1}};
                    d3d11::OutputData out;
                    out.desc.blendMode = config.blendMode;
                    out.target.renderTargetView = output.renderTargetView.Get();
                    out.target.info = {w, h, 1};
                    hbao::Result r;
                    // Runs `count` frames and waits until the newest one's timestamps are back.
                    const auto run = [&](uint32_t count) {
                        for (uint32_t frame = 0; frame < count && r; ++frame)
                            r = context->RenderAO(c, input, config.parameters, out);
                        c->Flush();
                        const uint64_t newest = context->GetStatistics().renderCalls - 1;
                        hbao::PassTimings t;
                        while (r && (r = context->GetCallTimings(newest, &t)) && !t.valid)
                            std::this_thread::yield();
                    };
                    const auto warmStart = std::chrono::steady_clock::now();
                    do {
                        run(std::max(before, 1u));
                    } while (r && std::chrono::steady_clock::now() - warmStart <
                                      std::chrono::milliseconds(300));
                    const uint64_t firstCall = context->GetStatistics().renderCalls;
                    const auto start = std::chrono::steady_clock::now();
                    run(before + measured);
                    const double wall = std::chrono::duration<double, std::milli>(
                                            std::chrono::steady_clock::now() - start)
                                            .count() /
                                        double(before + measured);
                    if (!r) {
                        std::fprintf(stderr, "error: %s %s: %s\n", view.name, config.name,
                                     r.detail);
                        return 1;
                    }
                    hbao::testing::TimedFrames timed;
                    for (uint32_t frame = before; frame < before + measured; ++frame) {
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

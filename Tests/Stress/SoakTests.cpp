// Soak: thousands of RenderAO calls on one context of each backend under test (Vulkan on lavapipe
// with the validation layer, GL compute and fragment on llvmpipe with KHR_debug), cycling through
// viewport sizes, parameters, features, output formats and blend modes. The cycle repeats a fixed
// list of frames, so after its first rounds a sound context is in a steady state that the test
// holds exactly:
//   - it creates no pipeline, image or memory allocation and holds the same GPU memory;
//   - the process's heap in use (mallinfo2) and resident size do not grow;
//   - each frame's output is bit for bit the output of the same frame one cycle earlier (stale
//     constants of a reused slot, a target of another size or a pass left out would change it),
//     and every value is finite and in [0, 1].
// HBAO_SOAK_CALLS sets the number of calls of each backend (default 3000). Under AddressSanitizer
// the process's memory is not held: its quarantine keeps freed blocks (up to 256 MB) and its
// allocator is not malloc's, so resident size grows and mallinfo2 reads 0 whatever the code does;
// there its leak check at exit is what finds a leak.
#include <gtest/gtest.h>
#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "BackendUnderTest.h"
#include "ProceduralScene.h"

namespace hbao::testing {
namespace {

constexpr uint32_t kDepthWidth = 64, kDepthHeight = 48;

// The frames of the cycle. What decides a context's target layout (viewport size, slice storage
// and layers, blur on or off, who writes the output, the debug view) is fixed per class, i % 8,
// and the eight classes are what the context's target cache keeps at once, so a sound cache
// creates nothing after the first round. Everything else (radius, steps, exponent, blur radius
// and sharpness profile, depth threshold, foreground and background AO, clamp mode, input
// normals, blend mode among the compute-written ones) changes from frame to frame.
constexpr uint32_t kClasses = 8;
constexpr uint32_t kCycle = 48;

struct SoakFrame {
    TestFrame frame;
    Parameters parameters;
    std::string what;
};

struct Scene {
    scenes::Camera camera;
    scenes::RenderedScene rendered;
};

const Scene& CourtyardScene() {
    static const Scene scene = [] {
        Scene s;
        s.camera = scenes::LookAt(scenes::Convention::D3D, {-2, 3, -6}, {0, 1, 4}, 60,
                                  double(kDepthWidth) / kDepthHeight, 0.1, 100);
        s.rendered = scenes::Render(scenes::Courtyard(), s.camera, {kDepthWidth, kDepthHeight});
        return s;
    }();
    return scene;
}

struct LayoutClass {
    Viewport viewport;
    bool dual;  // FP32 slices of two layers, else FP16 of one
    bool blur;
    OutputFormat format;
    RenderMask mask;
};

constexpr LayoutClass kLayoutClasses[kClasses] = {
    {{false, 0, 0, 0, 0, 0.0f, 1.0f},
     false,
     true,
     OutputFormat::RGBA32F,
     RenderMask::AmbientOcclusion},
    {{true, 8, 4, 48, 32, 0.0f, 1.0f},
     true,
     true,
     OutputFormat::RGBA16F,
     RenderMask::AmbientOcclusion},
    {{true, 0, 8, 40, 40, 0.0f, 1.0f},
     false,
     false,
     OutputFormat::RGBA8,
     RenderMask::AmbientOcclusion},
    {{true, 1, 31, 63, 17, 0.0f, 1.0f},
     true,
     false,
     OutputFormat::RGBA32F,
     RenderMask::AmbientOcclusion},
    {{false, 0, 0, 0, 0, 0.0f, 1.0f},
     true,
     true,
     OutputFormat::RGBA8,
     RenderMask::AmbientOcclusion},
    {{true, 8, 4, 48, 32, 0.0f, 1.0f},
     false,
     true,
     OutputFormat::RGBA32F,
     RenderMask::DebugNormals},
    {{true, 0, 8, 40, 40, 0.0f, 1.0f},
     true,
     true,
     OutputFormat::RGBA32F,
     RenderMask::AmbientOcclusion},
    {{true, 1, 31, 63, 17, 0.0f, 1.0f},
     false,
     true,
     OutputFormat::RGBA16F,
     RenderMask::AmbientOcclusion},
};

SoakFrame FrameOfCycle(uint32_t i) {
    const Scene& scene = CourtyardScene();
    const LayoutClass& c = kLayoutClasses[i % kClasses];
    const uint32_t round = i / kClasses;  // 0 .. kCycle / kClasses - 1
    SoakFrame f;
    TestFrame& t = f.frame;
    Parameters& p = f.parameters;
    t.depth.projection = scenes::ToProjection(scene.camera);
    t.depthImage = {kDepthWidth, kDepthHeight, 1, DepthFormat::D32,
                    &scene.rendered.hardwareDepth.texels};
    t.depth.viewport = c.viewport;
    p.depthStorage = c.dual ? DepthStorage::FP32 : DepthStorage::FP16;
    p.enableDualLayerAO = c.dual;
    if (c.dual) {
        t.secondDepthImage = {kDepthWidth, kDepthHeight, 1, DepthFormat::D32,
                              &scene.rendered.secondHardwareDepth.texels};
    }
    p.stepCount = (i + round) % 2 == 1 ? StepCount::Eight : StepCount::Four;
    const float radii[3] = {0.5f, 1.5f, 4.0f};
    p.radius = radii[(i + round) % 3];
    p.powerExponent = 1.0f + float(i % 7) * 0.5f;
    p.blur.enable = c.blur;
    p.blur.radius = round % 2 == 0 ? BlurRadius::Four : BlurRadius::Two;
    if (round % 3 == 1) p.blur.sharpnessProfile = {true, 4.0f, 2.0f, 20.0f};
    if ((i / 3) % 2 == 1) p.depthThreshold = {true, 20.0f, 50.0f};
    if (i % 11 == 3) p.foregroundAO = {true, 3.0f};
    if (i % 13 == 5) p.backgroundAO = {true, 30.0f};
    p.depthClampMode =
        (i / 5) % 2 == 1 ? DepthClampMode::ClampToBorder : DepthClampMode::ClampToEdge;
    if (round % 3 == 2 && c.mask == RenderMask::AmbientOcclusion) {
        t.normals.enable = true;
        t.normals.worldToView = scenes::ToMatrix4(scene.camera.view);
        t.normals.decodeScale = 2.0f;
        t.normals.decodeBias = -1.0f;
        t.normalTexels = &scene.rendered.worldNormals.texels;
    }
    // Overwrite and multiply are both written by the compute passes; a custom blend state (the
    // composite pass) would need a target layout of its own.
    t.output.blendMode = round % 2 == 0 ? BlendMode::OverwriteRGB : BlendMode::MultiplyRGB;
    t.output.renderMask = c.mask;
    t.outputFormat = c.format;
    t.outputClear = {0.75f, 0.5f, 1.0f, 0.25f};
    f.what = "frame " + std::to_string(i) + " (class " + std::to_string(i % kClasses) + ")";
    return f;
}

struct ProcessMemory {
    size_t heapInUse = 0;  // bytes malloc has handed out and not had back
    size_t resident = 0;   // bytes
};

ProcessMemory MeasureProcessMemory() {
    ProcessMemory m;
    m.heapInUse = mallinfo2().uordblks;
    if (FILE* f = std::fopen("/proc/self/statm", "r")) {
        unsigned long size = 0, resident = 0;
        if (std::fscanf(f, "%lu %lu", &size, &resident) == 2) resident *= 4096;
        m.resident = resident;
        std::fclose(f);
    }
    return m;
}

bool Sanitized() {
#ifdef HBAO_SOAK_SANITIZED
    return true;
#else
    return false;
#endif
}

uint32_t SoakCalls() {
    const char* env = std::getenv("HBAO_SOAK_CALLS");
    const long n = env != nullptr ? std::strtol(env, nullptr, 10) : 0;
    return n >= long{4 * kCycle} ? uint32_t(n) : 3000u;
}

class Soak : public ::testing::TestWithParam<std::string> {};

TEST_P(Soak, ThousandsOfAlternatingCallsStayFlat) {
    BackendUnderTest& backend = Backend(GetParam());
    ASSERT_EQ(backend.DeviceError(), "");
    ASSERT_EQ(backend.NotRunnableHere(), "");
    ASSERT_TRUE(backend.CreateContext({}).Ok());
    backend.TakeMessages();
    std::printf("  %s\n", backend.Describe().c_str());

    std::vector<SoakFrame> frames;
    for (uint32_t i = 0; i < kCycle; ++i)
        frames.push_back(FrameOfCycle(i));
    const uint32_t calls = SoakCalls();
    // Two rounds warm up: the first creates what each frame needs; the second settles the ring
    // of per-call slots and the retired target sets, which outlive their last use by a few calls.
    const uint32_t warmUp = 2 * kCycle;
    std::vector<std::vector<float>> previous(kCycle);
    ContextStatistics settled{};
    uint64_t settledBytes = 0;
    ProcessMemory settledMemory;
    // The process's memory every kCycle calls after warm-up. Drivers hold memory for work in flight
    // (llvmpipe's scenes and queues) whose amount at any one moment depends on how its threads
    // were scheduled: under a loaded CI machine one reading came 1.05 MB over the one before it
    // with nothing leaked. A leak raises the floor under every later reading, a driver's transient
    // raises single readings, so the least reading of the first and the last quarter are compared.
    std::vector<ProcessMemory> readings;
    size_t occludedFrames = 0;
    for (uint32_t call = 0; call < calls; ++call) {
        const SoakFrame& f = frames[call % kCycle];
        const Result r = backend.Render(f.frame, f.parameters);
        ASSERT_TRUE(r.Ok()) << "call " << call << ", " << f.what << ": " << StatusName(r.status)
                            << ": " << r.detail;
        std::vector<float> out = backend.ReadOutput();
        for (size_t k = 0; k < out.size(); ++k) {
            ASSERT_TRUE(std::isfinite(out[k]) && out[k] >= 0.0f && out[k] <= 1.0f)
                << "call " << call << ", " << f.what << ": value " << out[k] << " at " << k;
        }
        std::vector<float>& before = previous[call % kCycle];
        if (!before.empty()) {
            ASSERT_EQ(out, before) << "call " << call << ", " << f.what
                                   << ": differs from the same frame one cycle earlier";
        } else if (f.frame.output.blendMode == BlendMode::OverwriteRGB &&
                   f.frame.output.renderMask == RenderMask::AmbientOcclusion) {
            for (size_t k = 0; k < out.size(); k += 4) {
                if (out[k] < 0.9f) {
                    ++occludedFrames;
                    break;
                }
            }
        }
        before = std::move(out);
        const std::vector<std::string> messages = backend.TakeMessages();
        ASSERT_TRUE(messages.empty())
            << "call " << call << ", " << f.what << ": " << messages.front();
        if (call + 1 == warmUp) {
            settled = backend.Context()->GetStatistics();
            settledBytes = backend.Context()->GetAllocatedGpuMemoryBytes();
        }
        if (call + 1 >= warmUp && (call + 1 - warmUp) % kCycle == 0)
            readings.push_back(MeasureProcessMemory());
    }
    backend.ReleaseFrame();
    const ContextStatistics end = backend.Context()->GetStatistics();
    readings.push_back(MeasureProcessMemory());
    const size_t quarter = std::max<size_t>(1, readings.size() / 4);
    const auto least = [](auto first, auto last) {
        ProcessMemory m{SIZE_MAX, SIZE_MAX};
        for (auto it = first; it != last; ++it) {
            m.heapInUse = std::min(m.heapInUse, it->heapInUse);
            m.resident = std::min(m.resident, it->resident);
        }
        return m;
    };
    settledMemory = least(readings.begin(), readings.begin() + quarter);
    const ProcessMemory endMemory = least(readings.end() - quarter, readings.end());
    std::printf(
        "  %u calls: %llu pipelines, %llu images, %llu allocations created in all; "
        "%.2f MB GPU memory; heap in use %.2f -> %.2f MB, resident %.1f -> %.1f MB "
        "(least of the first and the last quarter of the readings after %u calls)\n",
        calls, (unsigned long long)end.pipelinesCreated, (unsigned long long)end.imagesCreated,
        (unsigned long long)end.memoryAllocations, double(settledBytes) / 1e6,
        double(settledMemory.heapInUse) / 1e6, double(endMemory.heapInUse) / 1e6,
        double(settledMemory.resident) / 1e6, double(endMemory.resident) / 1e6, warmUp);
    EXPECT_EQ(end.renderCalls, calls);
    EXPECT_EQ(end.pipelinesCreated, settled.pipelinesCreated);
    EXPECT_EQ(end.imagesCreated, settled.imagesCreated);
    EXPECT_EQ(end.memoryAllocations, settled.memoryAllocations);
    EXPECT_EQ(backend.Context()->GetAllocatedGpuMemoryBytes(), settledBytes);
    // The allowance is what the allocator's and the driver's own bookkeeping may move by
    // (BackendUnderTest::DriverHeapAllowanceBytes, 1 MB unless the backend measured more): the
    // two quarters lie about half the calls apart, so at 3000 calls a leak of about 700 bytes a
    // call (1400 where the allowance is 2 MB) or more exceeds it.
    const double allowance = backend.DriverHeapAllowanceBytes();
    if (!Sanitized()) {
        EXPECT_LE(double(endMemory.heapInUse), double(settledMemory.heapInUse) + allowance);
        EXPECT_LE(double(endMemory.resident), double(settledMemory.resident) + 4 * allowance);
    }
    // The overwriting AO frames of the courtyard do show occlusion: the soak is not of a no-op.
    EXPECT_GT(occludedFrames, 0u);
}

INSTANTIATE_TEST_SUITE_P(Backends, Soak, ::testing::Values("Vulkan", "GLCompute", "GLFragment"),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
}  // namespace hbao::testing

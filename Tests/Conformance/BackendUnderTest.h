// What the conformance and stress suites need of a GPU backend, and nothing of its API: a context,
// inputs uploaded from plain float arrays, RenderAO with the common descriptions, the output read
// back sample by sample, the internal targets read back where the backend exposes them, and the
// validation or debug messages its driver layer reported. A new backend implements this (and adds
// itself to Backends.cpp); the suites then run on it unchanged.
#pragma once

#include <hbao/HBAO.h>

#include <memory>
#include <string>
#include <vector>

#include "Core/TargetLayout.h"
#include "Reference/Reference.h"

namespace hbao::testing {

// D32: the backend's 32-bit float depth format (what a depth pre-pass writes); R32F: a colour
// texture (view depths, values a depth format cannot hold, and multisampled depth written
// sample by sample).
enum class DepthFormat { D32, R32F };
enum class OutputFormat { RGBA32F, RGBA16F, RGBA8 };

struct DepthImage {
    uint32_t width = 0, height = 0, samples = 1;
    DepthFormat format = DepthFormat::D32;
    const std::vector<float>* texels = nullptr;  // row-major, the samples of a texel together
};

struct TestFrame {
    DepthDesc depth;
    DepthImage depthImage;
    DepthImage secondDepthImage;  // texels null: none
    NormalDesc normals;
    const std::vector<reference::Float4>* normalTexels = nullptr;  // RGBA32F, depth's size
    OutputDesc output;
    OutputFormat outputFormat = OutputFormat::RGBA32F;
    uint32_t outputSamples = 1;
    reference::Float4 outputClear{0.25f, 0.5f, 0.75f, 0.5f};  // the output's contents before
};

struct ContextOptions {
    bool timestamps = false;
    BlurPasses blurPasses = BlurPasses::Auto;
};

class BackendUnderTest {
public:
    virtual ~BackendUnderTest() = default;

    // "Vulkan", "GLCompute", ...: the test-name suffix.
    virtual std::string Name() const = 0;
    // The device, driver and path, for the test log.
    virtual std::string Describe() const = 0;
    // Empty when the device came up; otherwise why not (the test fails).
    virtual std::string DeviceError() const = 0;
    // Empty when the backend can run in this process; otherwise why it cannot (the test fails
    // with this reason), e.g. a GL 3.2 context needs Mesa's version override set before the
    // process creates its first GL context.
    virtual std::string NotRunnableHere() const { return {}; }

    // Whether a single-sampled output of this format that allows unordered access is written by
    // the compute passes; false where the backend draws it through its graphics composite (a
    // D3D12 device without typed UAV loads of the format), which adds a pass to the plan.
    virtual bool ComputeWritesOutput(OutputFormat) const { return true; }
    // How far the driver's own bookkeeping may move the process heap over the soak's thousands of
    // calls, where the library allocates nothing a call (1 MB; the soak test says what a leak
    // must exceed it by). A backend whose driver was measured to move more says so here.
    virtual double DriverHeapAllowanceBytes() const { return 1e6; }

    // Replaces the context (if any) by a new one; ContextOf is null after a failure.
    virtual Result CreateContext(const ContextOptions& options) = 0;
    virtual void ReleaseContext() = 0;
    virtual ContextBase* Context() = 0;
    virtual Result GetTimings(PassTimings* timings) = 0;
    virtual Result GetCallTimings(uint64_t call, PassTimings* timings) = 0;
    // Waits until the GPU finished everything submitted.
    virtual void WaitIdle() = 0;

    // Uploads the frame's inputs, creates and fills its output, runs RenderAO and waits for it.
    // The frame's images stay alive for the reads below until the next Render or ReleaseFrame.
    virtual Result Render(const TestFrame& frame, const Parameters& parameters) = 0;
    virtual void ReleaseFrame() = 0;
    // The output of the last Render, RGBA floats, row-major, the samples of a pixel together.
    virtual std::vector<float> ReadOutput() = 0;
    // What the last Render's (single-sample) depth image holds, as the driver stored the upload.
    virtual std::vector<float> ReadStoredDepth() = 0;

    // The last RenderAO's internal target of this id, when the backend exposes it: its
    // description, and one layer read back (channels as stored, row-major).
    virtual const core::InternalTarget* FindTarget(core::TargetId id) = 0;
    virtual std::vector<float> ReadTarget(core::TargetId id, uint32_t layer) = 0;
    // The last RenderAO's tile ranges (nearest keys, then farthest); false when it kept none.
    virtual bool ReadTiles(std::vector<uint32_t>* keys, uint32_t* tileCount) = 0;

    // The validation-layer or debug-output messages (errors and warnings) since the last call.
    virtual std::vector<std::string> TakeMessages() = 0;
};

// Every backend the suites run on, by name, in the order the tests are instantiated.
const std::vector<std::string>& BackendNames();
// The backend of that name, created on first use and kept until the process ends.
BackendUnderTest& Backend(const std::string& name);

// The start of a backend suite's SetUp (the conformance and stress suites): the backend came up
// and can run in this process. The suites' main (OneBackendAProcess.cpp) runs each backend's tests
// in a process of their own, and CTest one test a process, so a backend that cannot run here is
// not what its name claims (a driver that ignores Mesa's GL version override, say): the test fails.
#define HBAO_SET_UP_BACKEND(backend)                                    \
    do {                                                                \
        ASSERT_EQ((backend).DeviceError(), "");                         \
        ASSERT_EQ((backend).NotRunnableHere(), "") << (backend).Name(); \
    } while (false)

// Factories, each in its backend's test folder.
std::unique_ptr<BackendUnderTest> MakeVulkanBackend();
enum class GLPath { Compute, ForcedFragment, GL32 };
std::unique_ptr<BackendUnderTest> MakeGLBackend(GLPath path);
std::unique_ptr<BackendUnderTest> MakeD3D12Backend();
// typedLoads: on a forwarding device that reports typed UAV loads of the output formats, so that
// the compute passes write the output (Tests/D3D11/TypedUavLoadsDevice.h).
std::unique_ptr<BackendUnderTest> MakeD3D11Backend(bool typedLoads);

}  // namespace hbao::testing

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
    // Empty when the backend can run in this process; otherwise why it cannot (the test is
    // skipped with this reason), e.g. a GL 3.2 context needs Mesa's version override set before
    // the process creates its first GL context.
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

// A process holds one GL version (Mesa's version override is process-wide), so GL 3.2 and the
// other GL paths cannot share one: a run of the whole program in one process skips whichever came
// second (BackendUnderTest::NotRunnableHere). CTest runs one test a process and says so
// (HBAO_ONE_TEST_PER_PROCESS, set by the registrations): there a backend that cannot run is not
// what its name claims (a driver that ignores the override, say), and the test fails.
bool OneTestPerProcess();

// Runs the current test again, alone, in a new process of this program, which holds no GL
// context yet, so a backend that cannot run in this process is still tested. Empty when that
// process ran exactly this one test and passed it (its "[  PASSED  ] 1 test." and this test's
// "[       OK ]" line, which *verdict then holds); otherwise why not, with the process's output.
std::string RunThisTestInItsOwnProcess(std::string* verdict);

// For a test's SetUp, where `backend` cannot run in this process: under CTest (one test a
// process) why the test fails; elsewhere it runs the test in a process of its own and returns why
// that failed, or sets *passedThere to that process's "[       OK ]" line when it passed. Empty
// and *passedThere empty where the backend can run here.
std::string RunWhereTheBackendCan(const BackendUnderTest& backend, std::string* passedThere);

// "Suite.Test" of the test running now, as gtest's OK line names it.
std::string CurrentTestName();

// The start of a backend suite's SetUp (the conformance and stress suites): the backend came up,
// and the test runs where the backend can. Where this process cannot hold the backend and the run
// is not CTest's one test a process, the test runs alone in a new process of this program, and
// its result there is its result here: a failure there fails it here with that process's output;
// a pass there (checked above: exactly this test ran and passed) is reported here as a skip that
// quotes that process's OK line, because the body cannot run in this process and would only
// repeat what was checked. Under CTest the backend runs in the test's own process, or the test
// fails; no test is skipped there.
#define HBAO_SET_UP_WHERE_THE_BACKEND_CAN(backend)                                                \
    do {                                                                                          \
        ASSERT_EQ((backend).DeviceError(), "");                                                   \
        std::string hbaoPassedThere;                                                              \
        const std::string hbaoFailure = RunWhereTheBackendCan((backend), &hbaoPassedThere);       \
        if (!hbaoFailure.empty()) FAIL() << hbaoFailure;                                          \
        if (!hbaoPassedThere.empty()) {                                                           \
            /* Never reached under CTest (one test a process), which CI runs: there a backend */  \
            /* that cannot run fails the test above. Asserted, so a skip cannot hide it. */       \
            ASSERT_FALSE(OneTestPerProcess()) << "a test was run elsewhere under CTest";          \
            /* The line quoted is this test's own pass in that process, nothing else. */          \
            ASSERT_EQ(hbaoPassedThere.rfind("[       OK ] " + CurrentTestName() + " (", 0), 0u)   \
                << hbaoPassedThere;                                                               \
            /* Not an unchecked test: in a whole-program run outside CTest, this test's body */   \
            /* ran, alone, in a new process of this program and passed there (its exit status, */ \
            /* "[  PASSED  ] 1 test." and this OK line, checked by RunThisTestInItsOwnProcess */  \
            /* and above). Its body cannot run in this process (a GL version is process-wide), */ \
            /* and a skip is gtest's only way for SetUp to end a test without running it: the */  \
            /* skip reports that pass, quoting its OK line; any failure there failed it above. */ \
            GTEST_SKIP() << "run in a process of its own, which passed it: " << hbaoPassedThere;  \
        }                                                                                         \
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

// The backends the conformance and stress suites run on: a new backend adds its name and factory
// here.
#include <gtest/gtest.h>

#ifndef _WIN32
#include <sys/wait.h>
#include <unistd.h>
#endif

#include <cstdio>
#include <cstdlib>
#include <map>
#include <stdexcept>

#include "BackendUnderTest.h"

namespace hbao::testing {

namespace {

struct Entry {
    const char* name;
    std::unique_ptr<BackendUnderTest> (*make)();
};

// The Windows build (Tests/Windows, run under wine) has D3D12 and D3D11 alone: its Vulkan and GL
// backends under test stand on Linux devices (lavapipe through the Vulkan loader, llvmpipe through
// EGL).
const Entry kBackends[] = {
#ifndef _WIN32
    {"Vulkan", [] { return MakeVulkanBackend(); }},
    {"GLCompute", [] { return MakeGLBackend(GLPath::Compute); }},
    {"GLFragment", [] { return MakeGLBackend(GLPath::ForcedFragment); }},
    {"GL32", [] { return MakeGLBackend(GLPath::GL32); }},
#endif
#ifdef HBAO_D3D12_BACKEND
    {"D3D12", [] { return MakeD3D12Backend(); }},
#endif
#ifdef HBAO_D3D11_BACKEND
    {"D3D11", [] { return MakeD3D11Backend(false); }},
    {"D3D11TypedLoads", [] { return MakeD3D11Backend(true); }},
#endif
};

}  // namespace

const std::vector<std::string>& BackendNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const Entry& e : kBackends)
            n.push_back(e.name);
        return n;
    }();
    return names;
}

bool OneTestPerProcess() {
    return std::getenv("HBAO_ONE_TEST_PER_PROCESS") != nullptr;
}

std::string CurrentTestName() {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    if (test == nullptr) return {};
    return std::string(test->test_suite_name()) + "." + test->name();
}

std::string RunThisTestInItsOwnProcess(std::string* verdict) {
    verdict->clear();
#ifdef _WIN32
    // Only a GL backend needs a process of its own, and the Windows build has none.
    return "running a test in a process of its own is implemented on Linux only";
#else
    const std::string name = CurrentTestName();
    if (name.empty()) return "no test is running";
    char self[4096];
    const ssize_t length = readlink("/proc/self/exe", self, sizeof(self) - 1);
    if (length <= 0) return "cannot read /proc/self/exe";
    const std::string program(self, static_cast<size_t>(length));
    // Single-quoted for the shell: test names and the build path hold no quote.
    if (program.find('\'') != std::string::npos || name.find('\'') != std::string::npos)
        return "the program path or test name holds a quote: " + program + " " + name;
    const std::string command =
        "HBAO_ONE_TEST_PER_PROCESS=1 '" + program + "' --gtest_filter='" + name + "' 2>&1";
    FILE* child = popen(command.c_str(), "r");
    if (child == nullptr) return "cannot start " + command;
    std::string output;
    char buffer[4096];
    for (size_t n; (n = std::fread(buffer, 1, sizeof(buffer), child)) > 0;)
        output.append(buffer, n);
    const int status = pclose(child);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        return command + " failed (status " + std::to_string(status) + "):\n" + output;
    // A filter that matched nothing also exits 0: the process must have run one test, this one,
    // and passed it (a skip prints no OK line and passes no test).
    const size_t ok = output.find("[       OK ] " + name + " (");
    if (output.find("[  PASSED  ] 1 test.") == std::string::npos || ok == std::string::npos)
        return command + " did not run exactly this test and pass it:\n" + output;
    *verdict = output.substr(ok, output.find('\n', ok) - ok);
    return {};
#endif
}

namespace {

std::map<std::string, std::unique_ptr<BackendUnderTest>>& MadeBackends() {
    static std::map<std::string, std::unique_ptr<BackendUnderTest>> made;
    return made;
}

// Every backend made is released after the last test, while every library of the process is
// still loaded. Left to the map's destructor at exit, the devices went in an order against the
// static destructors of libraries loaded after the map was made (the Vulkan loader's layers,
// which vkd3d calls into as a D3D12 device is destroyed), and a D3D12 conformance test that had
// passed crashed its process at exit twice in some 250 CTest runs (no backtrace was caught).
class ReleaseBackends final : public ::testing::Environment {
public:
    void TearDown() override { MadeBackends().clear(); }
};
[[maybe_unused]] ::testing::Environment* const kReleaseBackends =
    ::testing::AddGlobalTestEnvironment(new ReleaseBackends);

}  // namespace

BackendUnderTest& Backend(const std::string& name) {
    std::unique_ptr<BackendUnderTest>& backend = MadeBackends()[name];
    if (backend == nullptr) {
        for (const Entry& e : kBackends)
            if (name == e.name) backend = e.make();
        if (backend == nullptr) throw std::invalid_argument("no backend named " + name);
    }
    return *backend;
}

std::string RunWhereTheBackendCan(const BackendUnderTest& backend, std::string* passedThere) {
    passedThere->clear();
    const std::string notHere = backend.NotRunnableHere();
    if (notHere.empty()) return {};
    if (OneTestPerProcess())
        return backend.Name() + " cannot run in a process of its own: " + notHere;
    const std::string failed = RunThisTestInItsOwnProcess(passedThere);
    if (!failed.empty()) return notHere + "\n" + failed;
    return {};
}

}  // namespace hbao::testing

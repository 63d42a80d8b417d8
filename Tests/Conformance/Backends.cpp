// The backends the conformance and stress suites run on: a new backend adds its name and factory
// here.
#include <gtest/gtest.h>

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

}  // namespace hbao::testing

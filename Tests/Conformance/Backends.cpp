// The backends the conformance and stress suites run on: a new backend adds its name and factory
// here.
#include <gtest/gtest.h>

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

const Entry kBackends[] = {
    {"Vulkan", [] { return MakeVulkanBackend(); }},
    {"GLCompute", [] { return MakeGLBackend(GLPath::Compute); }},
    {"GLFragment", [] { return MakeGLBackend(GLPath::ForcedFragment); }},
    {"GL32", [] { return MakeGLBackend(GLPath::GL32); }},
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

BackendUnderTest& Backend(const std::string& name) {
    static std::map<std::string, std::unique_ptr<BackendUnderTest>> made;
    std::unique_ptr<BackendUnderTest>& backend = made[name];
    if (backend == nullptr) {
        for (const Entry& e : kBackends)
            if (name == e.name) backend = e.make();
        if (backend == nullptr) throw std::invalid_argument("no backend named " + name);
    }
    return *backend;
}

}  // namespace hbao::testing

// main() of the suites that run on every backend (conformance, stress, soak). A process holds one
// GL version (Mesa's version override is process-wide) and the Vulkan validation layer keeps
// vkd3d's D3D12 device from loading its own, so backends cannot all share one process. CTest runs
// one test a process (HBAO_ONE_TEST_PER_PROCESS, set by the registrations); any other run of the
// program lists the tests its arguments select and runs each backend's in a process of its own
// (HBAO_ONE_BACKEND_PER_PROCESS), with the same arguments and that backend's tests as the filter.
// Every selected test then runs in a process that can hold its backend, and a test whose backend
// cannot run where it runs fails (HBAO_SET_UP_BACKEND).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#ifndef _WIN32
#include <sys/wait.h>
#include <unistd.h>
#endif

#include "BackendUnderTest.h"

namespace {

#ifndef _WIN32
// Set in every process this main starts: there it runs the tests it is given, as gtest's main.
char kOneBackendPerProcess[] = "HBAO_ONE_BACKEND_PER_PROCESS=1";

// The backend a test runs on: its parameter's name ("GL32_NoBlur", "D3D12"), up to the first
// underscore, when that is a backend's name; empty for a test of no backend.
std::string BackendOf(const std::string& test) {
    const std::string parameter = test.substr(test.rfind('/') + 1);
    const std::string name = parameter.substr(0, parameter.find('_'));
    for (const std::string& backend : hbao::testing::BackendNames())
        if (name == backend) return backend;
    return {};
}

// Runs `arguments` (the program first) with `environment` added; its exit status, or -1.
int Run(const std::vector<std::string>& arguments, char* environment, std::string* output) {
    std::vector<char*> argv;
    for (const std::string& a : arguments)
        argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    int pipeEnds[2] = {-1, -1};
    if (output != nullptr && pipe(pipeEnds) != 0) return -1;
    const pid_t child = fork();
    if (child < 0) return -1;
    if (child == 0) {
        putenv(environment);
        if (output != nullptr) {
            dup2(pipeEnds[1], STDOUT_FILENO);
            close(pipeEnds[0]);
            close(pipeEnds[1]);
        }
        execv("/proc/self/exe", argv.data());
        _exit(127);
    }
    if (output != nullptr) {
        close(pipeEnds[1]);
        char buffer[4096];
        for (ssize_t n; (n = read(pipeEnds[0], buffer, sizeof(buffer))) > 0;)
            output->append(buffer, static_cast<size_t>(n));
        close(pipeEnds[0]);
    }
    int status = 0;
    if (waitpid(child, &status, 0) != child) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The tests `arguments` select, by backend (in the order gtest lists them), from the program's
// own --gtest_list_tests.
bool ListByBackend(std::vector<std::string> arguments,
                   std::map<std::string, std::vector<std::string>>* tests) {
    arguments.push_back("--gtest_list_tests");
    std::string listing;
    if (Run(arguments, kOneBackendPerProcess, &listing) != 0) {
        std::fprintf(stderr, "listing the tests failed:\n%s", listing.c_str());
        return false;
    }
    std::string suite;
    size_t start = 0;
    while (start < listing.size()) {
        size_t end = listing.find('\n', start);
        if (end == std::string::npos) end = listing.size();
        const std::string line = listing.substr(start, end - start);
        start = end + 1;
        if (line.empty()) continue;
        const std::string name = line.substr(0, line.find_first_of(" #", line[0] == ' ' ? 2 : 0));
        if (line[0] != ' ') {
            suite = name;  // "Suite." as listed
        } else {
            const std::string test = suite + name.substr(2);
            (*tests)[BackendOf(test)].push_back(test);
        }
    }
    return true;
}
#endif

}  // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> arguments(argv, argv + argc);
    ::testing::InitGoogleTest(&argc, argv);
#ifndef _WIN32
    const bool split = !::testing::GTEST_FLAG(list_tests) &&
                       std::getenv("HBAO_ONE_TEST_PER_PROCESS") == nullptr &&
                       std::getenv("HBAO_ONE_BACKEND_PER_PROCESS") == nullptr;
    if (split) {
        std::map<std::string, std::vector<std::string>> tests;
        if (!ListByBackend(arguments, &tests)) return 1;
        int failed = 0;
        for (const auto& [backend, names] : tests) {
            std::string filter = "--gtest_filter=";
            for (const std::string& name : names)
                filter += name + ":";
            std::vector<std::string> run = arguments;
            run.push_back(filter);
            std::printf("=== %s: %zu tests in a process of their own\n",
                        backend.empty() ? "no backend" : backend.c_str(), names.size());
            std::fflush(stdout);
            const int status = Run(run, kOneBackendPerProcess, nullptr);
            std::printf("=== %s: exit status %d\n",
                        backend.empty() ? "no backend" : backend.c_str(), status);
            failed += status != 0;
        }
        return failed == 0 ? 0 : 1;
    }
#endif
    return RUN_ALL_TESTS();
}

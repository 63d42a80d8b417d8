// A FIFO for the tests of code that must refuse one: opening a FIFO for reading blocks until a
// writer comes, so calling such code directly would hang the test instead of failing it.
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <future>
#include <string>

namespace hbao::testing {

class TestFifo {
public:
    explicit TestFifo(const std::string& name)
        : path_((std::filesystem::temp_directory_path() / name).string()) {
        std::filesystem::remove(path_);
        made_ = ::mkfifo(path_.c_str(), 0600) == 0;
    }
    ~TestFifo() { std::filesystem::remove(path_); }
    TestFifo(const TestFifo&) = delete;
    TestFifo& operator=(const TestFifo&) = delete;

    bool made() const { return made_; }
    const std::string& path() const { return path_; }

    // Runs `call` on a thread. True when it returns by itself within `seconds`; otherwise opens
    // the FIFO for writing, which lets a reader blocked in open() go on and read an empty file,
    // waits for the call and returns false.
    bool ReturnsWithoutAWriter(const std::function<void()>& call, int seconds = 10) const {
        std::future<void> done = std::async(std::launch::async, call);
        if (done.wait_for(std::chrono::seconds(seconds)) == std::future_status::ready) {
            done.get();
            return true;
        }
        const int writer = ::open(path_.c_str(), O_WRONLY);
        if (writer >= 0) ::close(writer);
        done.get();
        return false;
    }

private:
    std::string path_;
    bool made_ = false;
};

}  // namespace hbao::testing

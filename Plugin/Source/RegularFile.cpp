#include "RegularFile.h"

#include <filesystem>
#include <system_error>

namespace hbao::plugin {

std::string WhyNotARegularFile(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code error;
    const fs::file_status status = fs::status(path, error);
    switch (status.type()) {
        case fs::file_type::regular:
            return {};
        case fs::file_type::not_found:
            return path + ": cannot be opened: no such file";
        case fs::file_type::directory:
            return path + ": is not a regular file (a folder)";
        case fs::file_type::fifo:
            return path + ": is not a regular file (a FIFO)";
        case fs::file_type::socket:
            return path + ": is not a regular file (a socket)";
        case fs::file_type::block:
        case fs::file_type::character:
            return path + ": is not a regular file (a device)";
        default:
            break;
    }
    if (error) return path + ": cannot be opened: " + error.message();
    return path + ": is not a regular file";
}

}  // namespace hbao::plugin

// Opening a file the plugin reads (an ini file, plugin.json) only after checking it is a regular
// file: opening a FIFO blocks until something writes to it, and a folder or a device "opens" and
// reads as nothing or as garbage, so either would hang start-up or pass unnoticed.
#pragma once

#include <string>

namespace hbao::plugin {

// Empty when `path` names a regular file (links followed); otherwise why it is not one, as a
// whole message naming the path: "PATH: is not a regular file (a FIFO)".
std::string WhyNotARegularFile(const std::string& path);

}  // namespace hbao::plugin

#include "PluginResult.h"

#include <cstdarg>
#include <cstdio>

namespace hbao::plugin {

Result Success() {
    return Result{};
}

Result Fail(Status status, const char* format, ...) {
    Result result;
    result.status = status;
    va_list args;
    va_start(args, format);
    std::vsnprintf(result.detail, sizeof(result.detail), format, args);
    va_end(args);
    return result;
}

}  // namespace hbao::plugin

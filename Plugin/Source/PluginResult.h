// Building the library's Result in the plugin (the refusals of RenderView and GetTimings): a
// status plus a printf-style detail. The plugin's own copy, because the core's builder is not
// installed and the plugin builds against the installed headers only.
#pragma once

#include <hbao/Status.h>

namespace hbao::plugin {

Result Success();

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
Result
Fail(Status status, const char* format, ...);

}  // namespace hbao::plugin

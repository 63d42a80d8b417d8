// Building a Result: a status plus a printf-style detail that names the field at fault.
#pragma once

#include <hbao/Status.h>

namespace hbao::core {

Result Success();

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
Result
Fail(Status status, const char* format, ...);

}  // namespace hbao::core

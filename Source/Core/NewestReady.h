// GetTimings and GetCoverage for every context: the newest of the last `callsInFlight` calls (of
// `calls` made) whose report is ready, read with getCall(call, report).
#pragma once

#include <hbao/Status.h>

#include <cstdint>

#include "Core/ResultBuilder.h"

namespace hbao::core {

template <typename Report, typename GetCall>
Result NewestReady(uint64_t calls, uint32_t callsInFlight, Report* report, const char* name,
                   GetCall&& getCall) {
    if (report == nullptr) return Fail(Status::NullArgument, "%s is null", name);
    *report = Report{};
    for (uint64_t back = 0; back < callsInFlight && back < calls; ++back) {
        Result r = getCall(calls - 1 - back, report);
        if (!r || report->valid) return r;
    }
    return Success();
}

}  // namespace hbao::core

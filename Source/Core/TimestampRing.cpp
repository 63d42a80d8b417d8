#include "Core/TimestampRing.h"

namespace hbao::core {

uint32_t TimestampRing::Begin(uint64_t call) {
    Slot& slot = SlotOf(call);
    slot.call = call;
    slot.count = 0;
    return FirstQuery(call);
}

uint32_t TimestampRing::AfterPass(uint64_t call, PassKind kind) {
    Slot& slot = SlotOf(call);
    slot.kinds[slot.count++] = kind;
    return FirstQuery(call) + slot.count;
}

bool TimestampRing::Find(uint64_t call, uint32_t* firstQuery, uint32_t* stampCount) const {
    if (slots_.empty()) return false;
    const Slot& slot = SlotOf(call);
    if (slot.call != call || slot.count == 0) return false;
    *firstQuery = FirstQuery(call);
    *stampCount = slot.count + 1;
    return true;
}

void TimestampRing::Convert(uint64_t call, const uint64_t* stamps, double nanosecondsPerTick,
                            uint64_t tickMask, PassTimings* timings) const {
    const Slot& slot = SlotOf(call);
    *timings = PassTimings{};
    timings->valid = true;
    timings->call = call;
    timings->count = slot.count;
    for (uint32_t i = 0; i < slot.count; ++i) {
        const uint64_t ticks = (stamps[i + 1] - stamps[i]) & tickMask;
        timings->passes[i] = {PassName(slot.kinds[i]),
                              static_cast<double>(ticks) * nanosecondsPerTick * 1e-6};
        timings->totalMilliseconds += timings->passes[i].milliseconds;
    }
}

}  // namespace hbao::core

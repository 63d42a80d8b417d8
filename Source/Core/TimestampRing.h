// The timestamp bookkeeping every backend shares: one slot of queries per call in flight, each a
// stamp before the first pass and one after each pass, and the conversion of a slot's stamps into
// PassTimings. The backend owns the native queries (query index = the numbers here) and reads
// them back.
#pragma once

#include <hbao/HBAO.h>

#include <cstdint>
#include <vector>

#include "Core/PassPlan.h"
#include "Core/ResultBuilder.h"

namespace hbao::core {

class TimestampRing {
public:
    static constexpr uint32_t kStampsPerCall = PassPlan::kMaxPasses + 1;

    // Allocates the ring: `callsInFlight` slots.
    void Init(uint32_t callsInFlight) { slots_.assign(callsInFlight, Slot{}); }
    bool Enabled() const { return !slots_.empty(); }
    uint32_t QueryCount() const { return static_cast<uint32_t>(slots_.size()) * kStampsPerCall; }

    // Starts `call`'s slot: the query index of its start stamp (its slot's first query).
    uint32_t Begin(uint64_t call);
    // The query index of the stamp after `kind`, the next pass `call` records.
    uint32_t AfterPass(uint64_t call, PassKind kind);

    // Where `call`'s stamps are: false if its slot holds another call's (or none).
    bool Find(uint64_t call, uint32_t* firstQuery, uint32_t* stampCount) const;
    // `call`'s timings from its stampCount stamps (ticks), each interval masked to the
    // timestamp's valid bits and scaled to milliseconds.
    void Convert(uint64_t call, const uint64_t* stamps, double nanosecondsPerTick,
                 uint64_t tickMask, PassTimings* timings) const;

private:
    struct Slot {
        uint64_t call = ~0ull;
        uint32_t count = 0;
        PassKind kinds[PassPlan::kMaxPasses] = {};
    };
    Slot& SlotOf(uint64_t call) { return slots_[call % slots_.size()]; }
    const Slot& SlotOf(uint64_t call) const { return slots_[call % slots_.size()]; }
    uint32_t FirstQuery(uint64_t call) const {
        return static_cast<uint32_t>(call % slots_.size()) * kStampsPerCall;
    }
    std::vector<Slot> slots_;
};

}  // namespace hbao::core

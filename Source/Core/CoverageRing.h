// The coverage bookkeeping every backend shares. LinearizeDepth counts into the words after the
// tile ranges (HBAOShared.h's HBAO_COVERAGE_*); the end of a counting call copies them into its
// slot of a host-readable buffer the backend owns, one slot of kWords words per call in flight.
// Where the host reads that memory without a fence (Vulkan, D3D12), the slot is first set to
// kUnwritten, a value no count reaches (a viewport holds under 2^28 pixels): a slot none of whose
// words is kUnwritten any more holds the call's finished counts, whatever order the copy wrote
// them in.
#pragma once

#include <hbao/HBAO.h>

#include <cstdint>
#include <vector>

#include "Core/FrameSetup.h"
#include "HBAOShared.h"

namespace hbao::core {

class CoverageRing {
public:
    static constexpr uint32_t kWords = HBAO_COVERAGE_WORDS;
    static constexpr uint32_t kUnwritten = 0xffffffffu;

    // Allocates the ring: `callsInFlight` slots.
    void Init(uint32_t callsInFlight) { slots_.assign(callsInFlight, Slot{}); }
    uint64_t Bytes() const { return uint64_t{kWords} * sizeof(uint32_t) * slots_.size(); }

    // Starts `call`'s slot, a call of this setup (which counts where its plan keeps tile ranges);
    // the index of the slot's first word. Where the slots are mapped host memory (`mapped`, the
    // ring's first word; Vulkan, D3D12), the slot's words are marked unwritten: its previous call
    // is finished (the calls-in-flight contract).
    uint32_t Begin(uint64_t call, const FrameSetup& setup, uint32_t* mapped = nullptr);
    // Where `call`'s words are: false if its slot holds another call's, or it counted nothing.
    bool Find(uint64_t call, uint32_t* firstWord) const;
    // `call`'s report from its slot's words as read; not valid while any word is unwritten.
    void Convert(uint64_t call, const uint32_t (&words)[kWords], CoverageReport* report) const;
    // `call`'s report where the slots are host memory the GPU copies into (`mapped`, the ring's
    // first word; Vulkan, D3D12); not valid if its slot holds another call's or it is unwritten.
    void ReadMapped(uint64_t call, const uint32_t* mapped, CoverageReport* report) const;

private:
    struct Slot {
        uint64_t call = ~0ull;
        uint64_t pixels = 0;
        bool counts = false;
    };
    uint32_t FirstWord(uint64_t call) const {
        return static_cast<uint32_t>(call % slots_.size()) * kWords;
    }
    std::vector<Slot> slots_;
};

}  // namespace hbao::core

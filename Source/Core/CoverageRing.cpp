#include "Core/CoverageRing.h"

#include <algorithm>

namespace hbao::core {

uint32_t CoverageRing::Begin(uint64_t call, const FrameSetup& setup, uint32_t* mapped) {
    Slot& slot = slots_[call % slots_.size()];
    // LinearizeDepth counts every 16th row (hbaoCountsCoverage).
    const uint64_t rows = (setup.height + 15) / 16;
    slot = Slot{call, rows * setup.width, setup.plan.tileCount > 0};
    if (mapped != nullptr) std::fill_n(mapped + FirstWord(call), kWords, kUnwritten);
    return FirstWord(call);
}

bool CoverageRing::Find(uint64_t call, uint32_t* firstWord) const {
    if (slots_.empty()) return false;
    const Slot& slot = slots_[call % slots_.size()];
    if (slot.call != call || !slot.counts) return false;
    *firstWord = FirstWord(call);
    return true;
}

void CoverageRing::Convert(uint64_t call, const uint32_t (&words)[kWords],
                           CoverageReport* report) const {
    *report = CoverageReport{};
    const Slot& slot = slots_[call % slots_.size()];
    if (slot.call != call) return;
    uint64_t covered = 0, outOfReach = 0;
    for (uint32_t bank = 0; bank < HBAO_COVERAGE_BANKS; ++bank) {
        const uint32_t c = words[2 * bank + HBAO_COVERAGE_COVERED];
        const uint32_t o = words[2 * bank + HBAO_COVERAGE_OUT_OF_REACH];
        if (c == kUnwritten || o == kUnwritten) return;
        covered += c;
        outOfReach += o;
    }
    report->valid = true;
    report->call = call;
    report->pixels = slot.pixels;
    report->coveredPixels = covered;
    report->outOfReachPixels = outOfReach;
}

void CoverageRing::ReadMapped(uint64_t call, const uint32_t* mapped, CoverageReport* report) const {
    *report = CoverageReport{};
    uint32_t first = 0;
    if (!Find(call, &first)) return;
    uint32_t words[kWords];
    for (uint32_t i = 0; i < kWords; ++i)
        words[i] = reinterpret_cast<const volatile uint32_t*>(mapped)[first + i];
    Convert(call, words, report);
}

}  // namespace hbao::core

#include "Core/CoverageRing.h"

namespace hbao::core {

uint32_t CoverageRing::Begin(uint64_t call, uint64_t pixels, bool counts) {
    Slot& slot = slots_[call % slots_.size()];
    slot = Slot{call, pixels, counts};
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
    const uint32_t covered = words[HBAO_COVERAGE_COVERED];
    const uint32_t outOfReach = words[HBAO_COVERAGE_OUT_OF_REACH];
    if (slot.call != call || covered == kUnwritten || outOfReach == kUnwritten) return;
    report->valid = true;
    report->call = call;
    report->pixels = slot.pixels;
    report->coveredPixels = covered;
    report->outOfReachPixels = outOfReach;
}

}  // namespace hbao::core

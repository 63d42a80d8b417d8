// Validation of every input and parameter. Each bad value gets its own status and a detail that
// names the field and says what was expected; nothing is clamped.
#pragma once

#include <hbao/HBAO.h>

#include "Core/FrameDesc.h"

namespace hbao::core {

// Everything about the frame except the projection matrix (AnalyzeProjection checks that) and
// the parameters (ValidateParameters).
Result ValidateFrameDesc(const FrameDesc& frame, const Parameters& parameters);

bool IsValidSampleCount(uint32_t sampleCount);

// Both heap functions or neither: a heap that can allocate but not free (or the reverse) would
// leak or crash at release, so CreateContext refuses it.
Result ValidateCustomHeap(const CustomHeap& heap);

}  // namespace hbao::core

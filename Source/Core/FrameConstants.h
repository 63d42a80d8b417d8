// Turns a FrameSetup into the GPU constant block of Shaders/HBAOShared.h.
#pragma once

#include "Core/FrameSetup.h"
#include "HBAOShared.h"

namespace hbao::core {

// Pure arithmetic on the setup: no allocation, no validation (PrepareFrame did that).
void BuildFrameConstants(const FrameSetup& setup, const OutputDesc& output,
                         shader::HBAOFrameConstants* constants);

}  // namespace hbao::core

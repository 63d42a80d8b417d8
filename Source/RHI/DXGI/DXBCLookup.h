// What D3D11 and D3D12 share of their shaders: each compute pass's prebuilt DXBC, found by the
// variant and switch values every backend computes (D3D has no specialisation constants).
#pragma once

#include <hbao/Status.h>

#include "Core/PassPlan.h"
#include "DXBCShaders.h"

namespace hbao::dxgi {

// The DXBC of pass `index` of `plan`, for an output of this format index (OutputFormatIndex; any
// where no compute pass stores the output) and input sample count; null for the composite, which
// has shaders of its own. A combination of parameters the build did not make is refused, naming
// the pass, its variant and the switch values.
Result FindPassDxbc(const core::PassPlan& plan, uint32_t index, int outputFormatIndex,
                    bool msaaInput, const dxbc::DxbcShader** code);

}  // namespace hbao::dxgi

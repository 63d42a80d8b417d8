#include "RHI/DXGI/DXBCLookup.h"

#include <cstdio>

#include "Core/ResultBuilder.h"
#include "Core/ShaderVariants.h"
#include "RHI/DXGI/DXGIFormats.h"

namespace hbao::dxgi {

Result FindPassDxbc(const core::PassPlan& plan, uint32_t index, int outputFormatIndex,
                    bool msaaInput, const dxbc::DxbcShader** code) {
    *code = nullptr;
    const core::PlannedPass& pass = plan.passes[index];
    const core::PassShader shader = core::ShaderFor(pass.kind);
    if (shader.name == nullptr) return core::Success();
    // The qualifier only matters to a pass that stores the output; the others' code is the same
    // for every format (the build checks that the switches it is looked up on are all it reads).
    char variant[core::kVariantNameSize];
    core::ShaderVariantName(shader, OutputQualifier(outputFormatIndex), msaaInput, false, variant);
    const core::SwitchValues values = core::PassSwitchValues(plan.features, pass);
    *code = dxbc::FindDxbc(variant, values.values);
    if (*code != nullptr) return core::Success();
    char listed[128] = {};
    int used = 0;
    for (uint32_t s = 0; s < core::kSwitchCount && used < 120; ++s)
        used += std::snprintf(listed + used, sizeof(listed) - size_t(used), " %u=%d", s,
                              values.values[s]);
    return core::Fail(Status::ParameterOutOfRange,
                      "%s: no prebuilt DXBC of %s for switches%s (Shaders/D3D/PrebuiltSwitches.txt "
                      "lists the combinations built)",
                      core::PassName(pass.kind), variant, listed);
}

}  // namespace hbao::dxgi

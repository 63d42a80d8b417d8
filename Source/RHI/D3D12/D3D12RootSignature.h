// The one root signature of every pass, compute and graphics, built from the core's slot table:
// what the context binds its tables with, and what a test that runs the DXBC by itself binds with.
#pragma once

#include <hbao/Status.h>

#include <cstdint>

#include "RHI/D3D12/D3D12Api.h"

namespace hbao::d3d12 {

// One descriptor table whose entry i is slot i: consecutive slots of one descriptor type form
// one range, each at register = slot (the shaders' registers are their Vulkan bindings, as
// spirv-cross numbers them). A point, clamp-to-edge static sampler sits at s<slot> beside every
// sampled slot, as spirv-cross declares one beside each texture; the shaders only texelFetch or
// sample texel centres.
Result CreateSlotRootSignature(ID3D12Device* device, uint32_t nodeMask,
                               ID3D12RootSignature** rootSignature);

}  // namespace hbao::d3d12

// The D3D12 context's internal targets, visible to the backend's tests (which read them back to
// compare each pass with the CPU reference).
#pragma once

#include <hbao/D3D12.h>

#include <vector>

#include "Core/TargetLayout.h"
#include "RHI/D3D12/D3D12Api.h"

namespace hbao::d3d12 {

struct TargetTexture {
    core::InternalTarget desc;
    ID3D12Resource* resource = nullptr;
    DXGI_FORMAT format = DXGI_FORMAT_UNKNOWN;
    // Where the recording left it: COMMON when made, UNORDERED_ACCESS after every call (the
    // recording assumes calls run in the order they are recorded, as the constant ring does).
    D3D12_RESOURCE_STATES state = D3D12_RESOURCE_STATE_COMMON;
    uint64_t bytes = 0;
};

// The size-dependent targets of one target layout (viewport size and feature set).
struct TargetSet {
    std::vector<TargetTexture> textures;
    // Per-tile view-depth ranges (nearest keys, then farthest), written by LinearizeDepth, and the
    // upload buffer each call resets them from.
    ID3D12Resource* tiles = nullptr;
    ID3D12Resource* tileReset = nullptr;
    D3D12_RESOURCE_STATES tilesState = D3D12_RESOURCE_STATE_COMMON;
    uint32_t tileCount = 0;
    uint64_t tileBytes = 0;
    TargetTexture* Find(core::TargetId id);
    const TargetTexture* Find(core::TargetId id) const;
};

// The targets the last RenderAO recorded into, for tests; null when none.
const TargetSet* LastTargetSet(const Context* context);

}  // namespace hbao::d3d12

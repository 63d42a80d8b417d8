// The D3D11 context's internal targets, visible to the backend's tests (which read them back to
// compare each pass with the CPU reference).
#pragma once

#include <hbao/D3D11.h>

#include <vector>

#include "Core/TargetLayout.h"
#include "RHI/D3D11/D3D11Api.h"

namespace hbao::d3d11 {

struct TargetTexture {
    core::InternalTarget desc;
    ID3D11Texture2D* texture = nullptr;
    ID3D11ShaderResourceView* shaderResourceView = nullptr;  // the whole array
    ID3D11UnorderedAccessView* unorderedAccessView = nullptr;
    DXGI_FORMAT format = DXGI_FORMAT_UNKNOWN;
    uint64_t bytes = 0;
};

// The size-dependent targets of one target layout (viewport size and feature set).
struct TargetSet {
    std::vector<TargetTexture> textures;
    // Per-tile view-depth ranges (nearest keys, then farthest, then the coverage counters),
    // written by LinearizeDepth, and the immutable buffer each call resets them from.
    ID3D11Buffer* tiles = nullptr;
    ID3D11UnorderedAccessView* tilesView = nullptr;
    ID3D11Buffer* tileReset = nullptr;
    uint32_t tileCount = 0;
    uint64_t tileBytes = 0;
    TargetTexture* Find(core::TargetId id);
    const TargetTexture* Find(core::TargetId id) const;
};

// The targets the last RenderAO ran with, for tests; null when none.
const TargetSet* LastTargetSet(const Context* context);

}  // namespace hbao::d3d11

// Conversions between the core's terms and D3D12's: statuses, resource states, blend state and
// the frame description (the DXGI formats: RHI/DXGI/DXGIFormats.h).
#pragma once

#include <hbao/D3D12.h>

#include "Core/FrameDesc.h"
#include "Core/TargetLayout.h"
#include "RHI/D3D12/D3D12Api.h"
#include "RHI/DXGI/DXGIFormats.h"

namespace hbao::d3d12 {

// Releases one COM reference, if held, and forgets it.
template <typename T>
void ReleaseComObject(T*& object) {
    if (object != nullptr) object->Release();
    object = nullptr;
}

// D3DCallFailed naming the call and the HRESULT.
Result HrFail(const char* call, HRESULT result);

// A value a resource can be in: COMMON, one write state alone, or any combination of read
// states.
bool IsValidResourceState(uint32_t state);

// The output's blend mode as the composite's render target blend (debug views overwrite RGB).
D3D12_RENDER_TARGET_BLEND_DESC ToBlendDesc(const OutputDesc& output);

// The call's frame, on a backend with the capabilities in `backend`.
core::FrameDesc ToFrameDesc(const InputData& input, const OutputData& output,
                            const core::FrameDesc& backend);

}  // namespace hbao::d3d12

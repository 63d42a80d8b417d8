// Conversions between the core's terms and D3D11's: statuses, blend state and the frame
// description (the DXGI formats: RHI/DXGI/DXGIFormats.h).
#pragma once

#include <hbao/D3D11.h>

#include "Core/FrameDesc.h"
#include "RHI/D3D11/D3D11Api.h"
#include "RHI/DXGI/DXGIFormats.h"

namespace hbao::d3d11 {

// Releases one COM reference, if held, and forgets it.
template <typename T>
void ReleaseComObject(T*& object) {
    if (object != nullptr) object->Release();
    object = nullptr;
}

// D3DCallFailed naming the call and the HRESULT.
Result HrFail(const char* call, HRESULT result);

// The output's blend mode as the composite's render target blend (debug views overwrite RGB).
D3D11_RENDER_TARGET_BLEND_DESC ToBlendDesc(const OutputDesc& output);
bool SameBlend(const D3D11_RENDER_TARGET_BLEND_DESC& a, const D3D11_RENDER_TARGET_BLEND_DESC& b);

// The call's frame, on a backend with the capabilities in `backend`.
core::FrameDesc ToFrameDesc(const InputData& input, const OutputData& output,
                            const core::FrameDesc& backend);

}  // namespace hbao::d3d11

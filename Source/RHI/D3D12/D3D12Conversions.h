// Conversions between the core's terms and D3D12's: statuses, formats, resource states, blend
// state and the frame description.
#pragma once

#include <hbao/D3D12.h>

#include "Core/FrameDesc.h"
#include "Core/TargetLayout.h"
#include "RHI/D3D12/D3D12Api.h"

namespace hbao::d3d12 {

// Releases one COM reference, if held, and forgets it.
template <typename T>
void ReleaseComObject(T*& object) {
    if (object != nullptr) object->Release();
    object = nullptr;
}

// D3DCallFailed naming the call and the HRESULT.
Result HrFail(const char* call, HRESULT result);

// The compute passes' output formats, in the order of ContextImpl::typedUavLoads_: the UAV format
// of a resource of `format` (a typeless one viewed as its UNORM or FLOAT format) and its GLSL
// qualifier; -1 and null for a format the compute passes do not write.
int OutputFormatIndex(DXGI_FORMAT format);
DXGI_FORMAT OutputUavFormat(int index);
const char* OutputQualifier(int index);

// The view format an input's shader resource view gets when the application gives none: a depth
// or typeless depth format read as its depth, a colour format as itself; UNKNOWN for a format the
// shaders cannot read as float (integer or typeless colour formats).
DXGI_FORMAT ReadableViewFormat(DXGI_FORMAT resourceFormat);
// The render target view format of an output resource (a typeless one as UNORM or FLOAT).
DXGI_FORMAT RenderTargetFormat(DXGI_FORMAT resourceFormat);
DXGI_FORMAT ToDxgiFormat(core::TargetFormat format);

// A value a resource can be in: COMMON, one write state alone, or any combination of read
// states.
bool IsValidResourceState(uint32_t state);

// The output's blend mode as the composite's render target blend (debug views overwrite RGB).
D3D12_RENDER_TARGET_BLEND_DESC ToBlendDesc(const OutputDesc& output);

// The call's frame, on a backend with the capabilities in `backend`.
core::FrameDesc ToFrameDesc(const InputData& input, const OutputData& output,
                            const core::FrameDesc& backend);

}  // namespace hbao::d3d12

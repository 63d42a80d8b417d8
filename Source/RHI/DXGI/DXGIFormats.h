// What D3D11 and D3D12 share of DXGI: the formats the compute passes write, the view formats of
// the application's textures, and the internal targets' formats.
#pragma once

#ifdef _WIN32
#include <dxgiformat.h>
#else
// The Windows types first (vkd3d_dxgiformat.h needs them).
// clang-format off
#include <vkd3d_windows.h>
#include <vkd3d_dxgiformat.h>
// clang-format on
#endif

#include "Core/TargetLayout.h"

namespace hbao::dxgi {

// The compute passes' output formats, indexed 0-2 (RGBA8_UNORM, RGBA16_FLOAT, RGBA32_FLOAT): the
// UAV format of a resource of `format` (a typeless one viewed as its UNORM or FLOAT format) and
// its GLSL qualifier; -1 and null for a format the compute passes do not write.
constexpr int kOutputFormatCount = 3;
int OutputFormatIndex(DXGI_FORMAT format);
DXGI_FORMAT OutputUavFormat(int index);
const char* OutputQualifier(int index);

// The view format an input's shader resource view gets when the application gives none: a depth
// or typeless depth format read as its depth, a colour format as itself; UNKNOWN for a format the
// shaders cannot read as float (integer or typeless colour formats).
DXGI_FORMAT ReadableViewFormat(DXGI_FORMAT resourceFormat);
// Whether a shader resource view of this format reads as float: ReadableViewFormat's results
// (the depth formats' views among them) and nothing else.
bool IsFloatReadableView(DXGI_FORMAT viewFormat);
// The render target view format of an output resource (a typeless one as UNORM or FLOAT).
DXGI_FORMAT RenderTargetFormat(DXGI_FORMAT resourceFormat);
DXGI_FORMAT ToDxgiFormat(core::TargetFormat format);

}  // namespace hbao::dxgi

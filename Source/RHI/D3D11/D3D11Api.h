// The D3D11 declarations the backend builds against: the Windows SDK's (or MinGW's) d3d11.h, with
// NOMINMAX and WIDL_EXPLICIT_AGGREGATE_RETURNS (Source/CMakeLists.txt), which make the methods
// that return a structure follow the Windows calling convention under GCC.
#pragma once

// clang-format off
#include <windows.h>
#include <d3d11.h>
// clang-format on

namespace hbao::d3d11 {

template <typename T>
const GUID& IidOf() {
    return __uuidof(T);
}

}  // namespace hbao::d3d11

// The D3D12 declarations the backend builds against: the Windows SDK's (or MinGW's) d3d12.h on
// Windows, vkd3d's on Linux (the same COM interfaces and ABI, implemented over Vulkan). Both are
// included with NOMINMAX and WIDL_EXPLICIT_AGGREGATE_RETURNS (Source/CMakeLists.txt), which make
// the methods that return a structure (GetDesc, GetCPUDescriptorHandleForHeapStart) follow the
// Windows calling convention under GCC and Clang.
#pragma once

#ifdef _WIN32
#include <d3d12.h>
#else
// The Windows types first (vkd3d_d3d12.h needs them).
// clang-format off
#include <vkd3d_windows.h>
#include <vkd3d_d3d12.h>
// clang-format on
#endif

namespace hbao::d3d12 {

// The interface ID of T: __uuidof, which vkd3d's headers emulate with `typeof`, a GNU extension
// this project's C++20 without extensions lacks, so its template is called directly there.
template <typename T>
const GUID& IidOf() {
#ifdef _WIN32
    return __uuidof(T);
#else
    return __vkd3d_uuidof<T>();
#endif
}

}  // namespace hbao::d3d12

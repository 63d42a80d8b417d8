# The D3D12 test device (D3D12TestDevice.h) and the conformance suite's D3D12 backend under test,
# as the library hbao_d3d12_test_device, for the Linux tests (Tests/CMakeLists.txt: D3D12 from
# libvkd3d-utils) and the Windows build's (Tests/Windows: d3d12.dll, which hbao_d3d12 links there).
# Included where the targets are wanted, so that their build folder is the includer's.

# The device's helpers for multisampled images, compiled by the library's HLSL compiler.
set(hbao_d3d12_helpers ${CMAKE_CURRENT_BINARY_DIR}/D3D12TestShaders)
set(hbao_hlsl2dxbc ${HBAO_HLSL_COMPILER_DIR}/bin/hlsl2dxbc)
set(hbao_d3d12_helper_source ${CMAKE_CURRENT_LIST_DIR}/D3D12TestShaders.hlsl)
add_custom_command(
    OUTPUT ${hbao_d3d12_helpers}/D3D12TestShaders.inc
    COMMAND ${CMAKE_COMMAND} -E make_directory ${hbao_d3d12_helpers}
    COMMAND ${hbao_hlsl2dxbc} -T vs_5_0 -E FullScreen -o ${hbao_d3d12_helpers}/FullScreen.dxbc
            ${hbao_d3d12_helper_source}
    COMMAND ${hbao_hlsl2dxbc} -T ps_5_0 -E WriteSample -o ${hbao_d3d12_helpers}/WriteSample.dxbc
            ${hbao_d3d12_helper_source}
    COMMAND ${hbao_hlsl2dxbc} -T cs_5_0 -E ReadSamples -o ${hbao_d3d12_helpers}/ReadSamples.dxbc
            ${hbao_d3d12_helper_source}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${hbao_d3d12_helpers}/D3D12TestShaders.inc
            "-DINPUTS=kTestFullScreen=${hbao_d3d12_helpers}/FullScreen.dxbc;kTestWriteSample=${hbao_d3d12_helpers}/WriteSample.dxbc;kTestReadSamples=${hbao_d3d12_helpers}/ReadSamples.dxbc"
            -P ${CMAKE_CURRENT_LIST_DIR}/EmbedDxbc.cmake
    DEPENDS ${hbao_d3d12_helper_source} ${CMAKE_CURRENT_LIST_DIR}/EmbedDxbc.cmake
            ${HBAO_HLSL_COMPILER_DIR}/.complete
    COMMENT "hlsl2dxbc: the D3D12 test device's helpers"
    VERBATIM)
add_library(hbao_d3d12_test_device STATIC ${CMAKE_CURRENT_LIST_DIR}/D3D12TestDevice.cpp
            ${CMAKE_CURRENT_LIST_DIR}/D3D12BackendUnderTest.cpp
            ${hbao_d3d12_helpers}/D3D12TestShaders.inc)
target_include_directories(hbao_d3d12_test_device PUBLIC ${CMAKE_CURRENT_LIST_DIR}
                           PRIVATE ${hbao_d3d12_helpers} ${CMAKE_CURRENT_LIST_DIR}/../Conformance)
target_link_libraries(hbao_d3d12_test_device PUBLIC hbao_d3d12
                      PRIVATE hbao_core_internal hbao_reference hbao_warnings)
if(NOT WIN32)
    target_link_libraries(hbao_d3d12_test_device PUBLIC PkgConfig::VKD3D_UTILS)
endif()
target_compile_options(hbao_d3d12_test_device PRIVATE -Wno-missing-field-initializers)

# The Windows build's tests: Windows executables run under Debian's wine (run-under-wine.sh), in a
# wine prefix of this build tree. They share it one at a time (RESOURCE_LOCK), and each exits 77,
# a skip, where wine is not installed.
set(HBAO_WINE_PREFIX ${CMAKE_CURRENT_BINARY_DIR}/wine-prefix)
set(HBAO_RUN_UNDER_WINE ${CMAKE_CURRENT_SOURCE_DIR}/run-under-wine.sh)
set(hbao_wine_tests)

# The plugin's console variables on Windows: the table the Windows hbao_cvar_table prints is
# README.md's.
add_test(NAME Windows.CvarTableMatchesReadme
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cvar-table-matches-readme.sh
                 ${PROJECT_SOURCE_DIR}/README.md $<TARGET_FILE:hbao_cvar_table>)
list(APPEND hbao_wine_tests Windows.CvarTableMatchesReadme)

# The embedded DXBC on a D3D12 runtime under wine: the LinearizeDepth pass against the reference.
# Wine 8's own d3d12.dll reads back zeros on lavapipe, so ThirdParty/setup-wine-d3d12.sh fetches
# wine 10's at configure time (about 110 MB once per build tree; HBAO_WINE_D3D12_TEST=OFF for a
# build without network) and the executable is built beside it, where wine finds it first.
option(HBAO_WINE_D3D12_TEST
       "Fetch wine 10's d3d12.dll (Debian 13) and run the D3D12 test under wine" ON)
if(TARGET hbao_dxbc)
    set(HBAO_WINE_D3D12_DIR ${CMAKE_CURRENT_BINARY_DIR}/wine-d3d12)
    add_executable(hbao_windows_d3d12_test D3D12LinearizeDepth.cpp)
    target_link_libraries(hbao_windows_d3d12_test PRIVATE hbao_dxbc hbao_reference
                          hbao_core_internal d3d12 hbao_warnings)
    target_compile_definitions(hbao_windows_d3d12_test PRIVATE NOMINMAX
                               WIDL_EXPLICIT_AGGREGATE_RETURNS)
    set_target_properties(hbao_windows_d3d12_test PROPERTIES
                          RUNTIME_OUTPUT_DIRECTORY ${HBAO_WINE_D3D12_DIR})
    set(hbao_wine_d3d12_why "")
    if(NOT HBAO_WINE_D3D12_TEST)
        set(hbao_wine_d3d12_why "HBAO_WINE_D3D12_TEST is off")
    else()
        execute_process(COMMAND bash ${PROJECT_SOURCE_DIR}/ThirdParty/setup-wine-d3d12.sh
                                ${HBAO_WINE_D3D12_DIR}
                        RESULT_VARIABLE hbao_wine_d3d12_result)
        if(NOT hbao_wine_d3d12_result EQUAL 0)
            set(hbao_wine_d3d12_why "ThirdParty/setup-wine-d3d12.sh failed at configure time")
            message(WARNING "HBAO+: ${hbao_wine_d3d12_why} (its message is above): the D3D12 "
                            "test under wine is skipped; the Windows build goes on.")
        endif()
    endif()
    if(hbao_wine_d3d12_why STREQUAL "")
        add_test(NAME WindowsD3D12.LinearizeDepthUnderWine
                 COMMAND bash ${HBAO_RUN_UNDER_WINE} --display --native d3d12
                         $<TARGET_FILE:hbao_windows_d3d12_test>)
    else()
        add_test(NAME WindowsD3D12.LinearizeDepthUnderWine
                 COMMAND sh -c "echo 'skipped: no D3D12 runtime for wine: ${hbao_wine_d3d12_why}'; exit 77")
    endif()
    list(APPEND hbao_wine_tests WindowsD3D12.LinearizeDepthUnderWine)
endif()

set_tests_properties(${hbao_wine_tests} PROPERTIES ENVIRONMENT "WINEPREFIX=${HBAO_WINE_PREFIX}"
                     RESOURCE_LOCK hbao_wine_prefix SKIP_RETURN_CODE 77 TIMEOUT 300)

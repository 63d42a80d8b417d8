# The Windows build's tests: Windows executables run under Debian's wine (run-under-wine.sh), in a
# wine prefix of this build tree. They share it one at a time (RESOURCE_LOCK), and each exits 77,
# a skip, where wine is not installed. The D3D12 ones are the Linux D3D12 tests' sources built for
# Windows (Tests/D3D12, Tests/Conformance) and one check of the DXBC on D3D12 alone.
set(HBAO_WINE_PREFIX ${CMAKE_CURRENT_BINARY_DIR}/wine-prefix)
set(HBAO_RUN_UNDER_WINE ${CMAKE_CURRENT_SOURCE_DIR}/run-under-wine.sh)
set(hbao_wine_tests)

# The plugin's console variables on Windows: the table the Windows hbao_cvar_table prints is
# README.md's.
add_test(NAME Windows.CvarTableMatchesReadme
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cvar-table-matches-readme.sh
                 ${PROJECT_SOURCE_DIR}/README.md $<TARGET_FILE:hbao_cvar_table>)
list(APPEND hbao_wine_tests Windows.CvarTableMatchesReadme)

# The D3D12 tests on a D3D12 runtime under wine. Wine 8's own d3d12.dll reads back zeros on
# lavapipe, so ThirdParty/setup-wine-d3d12.sh fetches wine 10's at configure time (about 110 MB
# once per build tree; HBAO_WINE_D3D12_TEST=OFF for a build without network) and the executables
# are built beside it, where wine finds it first.
option(HBAO_WINE_D3D12_TEST
       "Fetch wine 10's d3d12.dll (Debian 13) and run the D3D12 tests under wine" ON)
if(TARGET hbao_d3d12)
    set(HBAO_WINE_D3D12_DIR ${CMAKE_CURRENT_BINARY_DIR}/wine-d3d12)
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
                            "tests under wine are skipped; the Windows build goes on.")
        endif()
    endif()
    # NAME runs the executable TARGET, built beside the fetched d3d12.dll, under wine with ARGS.
    function(hbao_add_wine_d3d12_test name target)
        set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${HBAO_WINE_D3D12_DIR})
        if(hbao_wine_d3d12_why STREQUAL "")
            add_test(NAME ${name}
                     COMMAND bash ${HBAO_RUN_UNDER_WINE} --display --native d3d12
                             $<TARGET_FILE:${target}> ${ARGN})
        else()
            add_test(NAME ${name}
                     COMMAND sh -c "echo 'skipped: no D3D12 runtime for wine: ${hbao_wine_d3d12_why}'; exit 77")
        endif()
        set(hbao_wine_tests ${hbao_wine_tests} ${name} PARENT_SCOPE)
    endfunction()

    # The Linux D3D12 tests built for Windows, on GoogleTest built from Debian's sources (Debian has
    # no Windows build of it): the D3D12 context's own tests, and the conformance suite with the
    # D3D12 backend alone (Tests/Conformance/Backends.cpp). Each program runs in one wine process:
    # a process a test would add a wine and Xvfb start (seconds) to each.
    set(HBAO_GOOGLETEST_SOURCE /usr/src/googletest)
    if(NOT EXISTS ${HBAO_GOOGLETEST_SOURCE}/CMakeLists.txt)
        hbao_require_package(FALSE "GoogleTest's sources (${HBAO_GOOGLETEST_SOURCE})" "googletest")
    endif()
    set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
    set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
    add_subdirectory(${HBAO_GOOGLETEST_SOURCE} ${CMAKE_CURRENT_BINARY_DIR}/googletest
                     EXCLUDE_FROM_ALL)

    set(hbao_tests ${PROJECT_SOURCE_DIR}/Tests)
    add_library(hbao_test_scenes STATIC ${hbao_tests}/Scenes/ProceduralScene.cpp)
    target_include_directories(hbao_test_scenes PUBLIC ${hbao_tests}/Scenes)
    target_link_libraries(hbao_test_scenes PUBLIC hbao_reference glm::glm PRIVATE hbao_warnings)
    include(${hbao_tests}/D3D12/D3D12TestDevice.cmake)

    # The plugin's D3D12 tests read plugin.json and Config/ of the source tree through wine's Z:
    # drive, which maps / (a path from the root is on the current drive, Z: under wine).
    add_executable(hbao_d3d12_tests ${hbao_tests}/D3D12/D3D12ContextTests.cpp
                   ${hbao_tests}/D3D12/D3D12PluginTests.cpp ${hbao_tests}/Vulkan/AllocationCounter.cpp)
    target_link_libraries(hbao_d3d12_tests PRIVATE hbao_d3d12_test_device hbao_test_scenes
                          hbao_plugin GTest::gtest GTest::gtest_main hbao_warnings)
    target_compile_definitions(hbao_d3d12_tests PRIVATE
        HBAO_CONFIG_DIR="${PROJECT_SOURCE_DIR}/Config"
        HBAO_PLUGIN_DESCRIPTOR="${PROJECT_SOURCE_DIR}/plugin.json")
    target_compile_options(hbao_d3d12_tests PRIVATE -Wno-missing-field-initializers)
    hbao_add_wine_d3d12_test(WindowsD3D12.ContextTestsUnderWine hbao_d3d12_tests)

    add_library(hbao_backends_under_test STATIC ${hbao_tests}/Conformance/Backends.cpp)
    target_include_directories(hbao_backends_under_test PUBLIC ${hbao_tests}/Conformance)
    target_link_libraries(hbao_backends_under_test PUBLIC hbao_d3d12_test_device hbao_reference
                          GTest::gtest PRIVATE hbao_warnings)
    target_compile_definitions(hbao_backends_under_test PRIVATE HBAO_D3D12_BACKEND)
    add_executable(hbao_conformance_tests ${hbao_tests}/Conformance/ConformanceTests.cpp)
    target_link_libraries(hbao_conformance_tests PRIVATE hbao_backends_under_test hbao_test_scenes
                          hbao_reference hbao_dxbc GTest::gtest GTest::gtest_main hbao_warnings)
    target_compile_definitions(hbao_conformance_tests PRIVATE HBAO_DXBC_TABLE)
    # The D3D12 cases, and the check that each compute pass they plan is prebuilt; FusedBlur names
    # Vulkan and GL compute, which this build has not.
    hbao_add_wine_d3d12_test(WindowsD3D12.ConformanceUnderWine hbao_conformance_tests
                             "--gtest_filter=*D3D12*:D3DShaders.*")
endif()

# The D3D11 tests: the context's own and the plugin's on it (D3D11ContextTests.cpp,
# D3D11PluginTests.cpp) and the conformance suite with the D3D11 backend alone, on wine's own
# d3d11.dll (wined3d, over llvmpipe).
if(TARGET hbao_d3d11)
    add_library(hbao_d3d11_test_device STATIC ${hbao_tests}/D3D11/D3D11TestDevice.cpp
                ${hbao_tests}/D3D11/D3D11BackendUnderTest.cpp ${hbao_d3d12_helpers}/D3D12TestShaders.inc)
    target_include_directories(hbao_d3d11_test_device PUBLIC ${hbao_tests}/D3D11 ${hbao_d3d12_helpers}
                               PRIVATE ${hbao_tests}/Conformance)
    target_link_libraries(hbao_d3d11_test_device PUBLIC hbao_d3d11 dxgi
                          PRIVATE hbao_core_internal hbao_reference hbao_warnings)
    target_compile_options(hbao_d3d11_test_device PRIVATE -Wno-missing-field-initializers)

    add_executable(hbao_d3d11_tests ${hbao_tests}/D3D11/D3D11ContextTests.cpp
                   ${hbao_tests}/D3D11/D3D11PluginTests.cpp)
    target_link_libraries(hbao_d3d11_tests PRIVATE hbao_d3d11_test_device hbao_test_scenes
                          hbao_plugin hbao_core_internal GTest::gtest GTest::gtest_main
                          hbao_warnings)
    target_compile_definitions(hbao_d3d11_tests PRIVATE
        HBAO_CONFIG_DIR="${PROJECT_SOURCE_DIR}/Config"
        HBAO_PLUGIN_DESCRIPTOR="${PROJECT_SOURCE_DIR}/plugin.json")
    target_compile_options(hbao_d3d11_tests PRIVATE -Wno-missing-field-initializers)

    add_library(hbao_d3d11_backends_under_test STATIC ${hbao_tests}/Conformance/Backends.cpp)
    target_include_directories(hbao_d3d11_backends_under_test PUBLIC ${hbao_tests}/Conformance)
    target_link_libraries(hbao_d3d11_backends_under_test PUBLIC hbao_d3d11_test_device
                          hbao_reference GTest::gtest PRIVATE hbao_warnings)
    target_compile_definitions(hbao_d3d11_backends_under_test PRIVATE HBAO_D3D11_BACKEND)
    add_executable(hbao_d3d11_conformance_tests ${hbao_tests}/Conformance/ConformanceTests.cpp)
    target_link_libraries(hbao_d3d11_conformance_tests PRIVATE hbao_d3d11_backends_under_test
                          hbao_test_scenes hbao_reference hbao_dxbc GTest::gtest GTest::gtest_main
                          hbao_warnings)
    target_compile_definitions(hbao_d3d11_conformance_tests PRIVATE HBAO_DXBC_TABLE)

    # The D3D11 benchmark (figures, not a test; one small run on each driver checks it works).
    add_executable(hbao_d3d11_benchmark ${hbao_tests}/Benchmarks/D3D11Benchmark.cpp)
    target_include_directories(hbao_d3d11_benchmark PRIVATE ${hbao_tests}/Benchmarks)
    target_link_libraries(hbao_d3d11_benchmark PRIVATE hbao_d3d11_test_device hbao_test_scenes
                          hbao_warnings)
    target_compile_options(hbao_d3d11_benchmark PRIVATE -Wno-missing-field-initializers)
    add_test(NAME WindowsD3D11.BenchmarkRunsUnderWine
             COMMAND bash ${HBAO_RUN_UNDER_WINE} --display $<TARGET_FILE:hbao_d3d11_benchmark>
                     --size 64x36 --frames 3 --warmup 1)
    list(APPEND hbao_wine_tests WindowsD3D11.BenchmarkRunsUnderWine)

    # The scene tests' cases on D3D11 against the Vulkan frames the release preset's scene tests
    # wrote (SceneExport.*: run-all-tests.sh runs that preset first).
    set(HBAO_VULKAN_SCENE_FRAMES ${PROJECT_SOURCE_DIR}/build/release/Tests/SceneTests/vulkan-frames
        CACHE PATH "Where the release build's scene tests write the Vulkan frames")
    add_executable(hbao_d3d11_scene_agreement ${hbao_tests}/D3D11/D3D11SceneAgreement.cpp)
    target_include_directories(hbao_d3d11_scene_agreement PRIVATE ${hbao_tests}/SceneTests)
    target_link_libraries(hbao_d3d11_scene_agreement PRIVATE hbao_d3d11_test_device hbao_warnings)
    target_compile_options(hbao_d3d11_scene_agreement PRIVATE -Wno-missing-field-initializers)
    add_test(NAME WindowsD3D11.SceneFramesAgreeWithVulkanWithinTwo255ths
             COMMAND bash ${HBAO_RUN_UNDER_WINE} --display
                     $<TARGET_FILE:hbao_d3d11_scene_agreement> ${HBAO_VULKAN_SCENE_FRAMES})
    list(APPEND hbao_wine_tests WindowsD3D11.SceneFramesAgreeWithVulkanWithinTwo255ths)

    add_test(NAME WindowsD3D11.ContextTestsUnderWine
             COMMAND bash ${HBAO_RUN_UNDER_WINE} --display $<TARGET_FILE:hbao_d3d11_tests>)
    add_test(NAME WindowsD3D11.ConformanceUnderWine
             COMMAND bash ${HBAO_RUN_UNDER_WINE} --display
                     $<TARGET_FILE:hbao_d3d11_conformance_tests> "--gtest_filter=*D3D11*")
    list(APPEND hbao_wine_tests WindowsD3D11.ContextTestsUnderWine WindowsD3D11.ConformanceUnderWine)

    # The same two programs on DXVK (D3D11 over Vulkan, on lavapipe): Debian 13's DLLs, fetched at
    # configure time by ThirdParty/setup-dxvk.sh (about 2 MB once per build tree;
    # HBAO_WINE_DXVK_TEST=OFF for a build without network); the executables are copied beside
    # them, where wine finds them first (WINEDLLOVERRIDES d3d11,dxgi=n).
    option(HBAO_WINE_DXVK_TEST "Fetch DXVK (Debian 13) and run the D3D11 tests on it under wine" ON)
    set(HBAO_WINE_DXVK_DIR ${CMAKE_CURRENT_BINARY_DIR}/wine-dxvk)
    set(hbao_dxvk_why "")
    if(NOT HBAO_WINE_DXVK_TEST)
        set(hbao_dxvk_why "HBAO_WINE_DXVK_TEST is off")
    else()
        execute_process(COMMAND bash ${PROJECT_SOURCE_DIR}/ThirdParty/setup-dxvk.sh
                                ${HBAO_WINE_DXVK_DIR}
                        RESULT_VARIABLE hbao_dxvk_result)
        if(NOT hbao_dxvk_result EQUAL 0)
            set(hbao_dxvk_why "ThirdParty/setup-dxvk.sh failed at configure time")
            message(WARNING "HBAO+: ${hbao_dxvk_why} (its message is above): the D3D11 tests on "
                            "DXVK are skipped; the Windows build goes on.")
        endif()
    endif()
    foreach(target hbao_d3d11_tests hbao_d3d11_conformance_tests hbao_d3d11_benchmark
                   hbao_d3d11_scene_agreement)
        add_custom_command(TARGET ${target} POST_BUILD
                           COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:${target}>
                                   ${HBAO_WINE_DXVK_DIR}/
                           VERBATIM)
    endforeach()
    if(hbao_dxvk_why STREQUAL "")
        # Not the forced typed-load test (TypedUavLoadsDevice.h): DXVK compiles a typed UAV load
        # only where the Vulkan device reads storage images without a format, which it reports
        # lavapipe does not.
        add_test(NAME WindowsD3D11.ContextTestsUnderDXVK
                 COMMAND bash ${HBAO_RUN_UNDER_WINE} --display --native d3d11 --native dxgi
                         ${HBAO_WINE_DXVK_DIR}/hbao_d3d11_tests.exe
                         "--gtest_filter=-*ComputeWrittenOutputEqualsTheComposites*")
        add_test(NAME WindowsD3D11.ConformanceUnderDXVK
                 COMMAND bash ${HBAO_RUN_UNDER_WINE} --display --native d3d11 --native dxgi
                         ${HBAO_WINE_DXVK_DIR}/hbao_d3d11_conformance_tests.exe
                         "--gtest_filter=*D3D11*:-*D3D11TypedLoads*")
        add_test(NAME WindowsD3D11.SceneFramesAgreeWithVulkanUnderDXVK
                 COMMAND bash ${HBAO_RUN_UNDER_WINE} --display --native d3d11 --native dxgi
                         ${HBAO_WINE_DXVK_DIR}/hbao_d3d11_scene_agreement.exe
                         ${HBAO_VULKAN_SCENE_FRAMES})
    else()
        foreach(name WindowsD3D11.ContextTestsUnderDXVK WindowsD3D11.ConformanceUnderDXVK
                     WindowsD3D11.SceneFramesAgreeWithVulkanUnderDXVK)
            add_test(NAME ${name}
                     COMMAND sh -c "echo 'skipped: no DXVK for wine: ${hbao_dxvk_why}'; exit 77")
        endforeach()
    endif()
    list(APPEND hbao_wine_tests WindowsD3D11.ContextTestsUnderDXVK WindowsD3D11.ConformanceUnderDXVK
         WindowsD3D11.SceneFramesAgreeWithVulkanUnderDXVK)
endif()

set_tests_properties(${hbao_wine_tests} PROPERTIES ENVIRONMENT "WINEPREFIX=${HBAO_WINE_PREFIX}"
                     RESOURCE_LOCK hbao_wine_prefix SKIP_RETURN_CODE 77 TIMEOUT 300)

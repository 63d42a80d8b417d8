# The scene tests: manifest.json's cases rendered by the mini-engine and compared with goldens.
add_executable(hbao_scene_tests SceneTests.cpp ImageCompare.cpp ImageCompareTests.cpp)
target_link_libraries(hbao_scene_tests PRIVATE hbao_mini_engine_core hbao_mini_gl_renderer
                      nlohmann_json::nlohmann_json
                      GTest::gtest hbao_warnings)
target_compile_definitions(hbao_scene_tests PRIVATE
    HBAO_SCENE_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    HBAO_SCENE_TESTS_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/output"
    HBAO_SCENE_FRAMES_DIR="${CMAKE_CURRENT_BINARY_DIR}/vulkan-frames"
    HBAO_ASSIMP_MODELS="/usr/share/assimp/models"
    HBAO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# With the D3D12 backend built, every case also runs through the D3D12 context on the Vulkan
# engine's inputs (D3D12SceneRun.cpp) and must agree with Vulkan.
if(HBAO_BUILD_D3D12)
    target_sources(hbao_scene_tests PRIVATE D3D12SceneRun.cpp)
    target_link_libraries(hbao_scene_tests PRIVATE hbao_d3d12_test_device)
    target_compile_definitions(hbao_scene_tests PRIVATE HBAO_D3D12_SCENES)
    if(HBAO_SANITIZE)
        set_source_files_properties(D3D12SceneRun.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
    endif()
endif()
gtest_discover_tests(hbao_scene_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300 ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")
# The same cases on OpenGL (llvmpipe through EGL, KHR_debug on) against Goldens/gl/.
gtest_discover_tests(hbao_scene_tests DISCOVERY_TIMEOUT 60 EXTRA_ARGS --rhi gl TEST_PREFIX "GL."
                     TEST_FILTER "Manifest/*"
                     PROPERTIES TIMEOUT 300 ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")

# The windowed mode (GLFW + Dear ImGui) under Xvfb, checked by its screenshot.
add_executable(hbao_screenshot_check ScreenshotCheck.cpp ImageCompare.cpp)
target_link_libraries(hbao_screenshot_check PRIVATE hbao_mini_engine_core hbao_warnings)
find_program(HBAO_XVFB_RUN xvfb-run)
hbao_require_package(HBAO_XVFB_RUN "xvfb-run" "xvfb")
add_test(NAME MiniEngine.WindowedModeUnderXvfb
         COMMAND ${CMAKE_COMMAND} -DENGINE=$<TARGET_FILE:hbao_mini_engine>
                 -DXVFB_RUN=${HBAO_XVFB_RUN} -DCHECK=$<TARGET_FILE:hbao_screenshot_check>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/windowed
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/WindowedModeTest.cmake)
set_tests_properties(MiniEngine.WindowedModeUnderXvfb PROPERTIES TIMEOUT 300
                     ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")
# The same on OpenGL: a GL 4.5 core debug context of the window (GLX, llvmpipe), against the
# headless --rhi gl frame (EGL, llvmpipe).
add_test(NAME MiniEngine.WindowedModeUnderXvfbOnGL
         COMMAND ${CMAKE_COMMAND} -DENGINE=$<TARGET_FILE:hbao_mini_engine>
                 -DXVFB_RUN=${HBAO_XVFB_RUN} -DCHECK=$<TARGET_FILE:hbao_screenshot_check>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/windowed-gl -DRHI=gl
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/WindowedModeTest.cmake)
set_tests_properties(MiniEngine.WindowedModeUnderXvfbOnGL PROPERTIES TIMEOUT 300
                     ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")

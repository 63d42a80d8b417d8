# Accuracy references 2 and 3 (../shared/DESIGN.md): the converged HBAO+ estimator and the
# ray-traced ground truth (Embree), the hbao_ground_truth tool and their tests. README.md here.
find_package(embree 3 CONFIG QUIET)
hbao_require_package(embree_FOUND "Embree 3" "libembree-dev")

add_library(hbao_ground_truth STATIC GroundTruth.cpp GroundTruthCache.cpp ConvergedEstimator.cpp)
target_include_directories(hbao_ground_truth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# ViewCamera.h and GltfScene.h come with hbao_gltf_scene's include folder (Tests/MiniEngine); of
# the mini-engine only those headers' data are read, nothing is linked for them.
target_link_libraries(hbao_ground_truth PUBLIC hbao_gltf_scene hbao_reference glm::glm
                      PRIVATE embree hbao_warnings)
target_compile_definitions(hbao_ground_truth PRIVATE
    HBAO_GROUND_TRUTH_DEFAULT_CACHE="${PROJECT_BINARY_DIR}/ground-truth-cache")

add_executable(hbao_ground_truth_tool GroundTruthTool.cpp)
set_target_properties(hbao_ground_truth_tool PROPERTIES OUTPUT_NAME hbao_ground_truth)
target_link_libraries(hbao_ground_truth_tool PRIVATE hbao_ground_truth hbao_mini_engine_core
                      CLI11::CLI11 hbao_warnings)
target_compile_options(hbao_ground_truth_tool PRIVATE -Wno-missing-field-initializers)

set(HBAO_GROUND_TRUTH_TEST_WORK ${CMAKE_CURRENT_BINARY_DIR}/test-work)
add_executable(hbao_ground_truth_tests GroundTruthTests.cpp ConvergedEstimatorTests.cpp)
target_link_libraries(hbao_ground_truth_tests PRIVATE hbao_ground_truth hbao_mini_engine_core
                      hbao_test_scenes GTest::gtest GTest::gtest_main hbao_warnings)
target_compile_options(hbao_ground_truth_tests PRIVATE -Wno-missing-field-initializers)
target_compile_definitions(hbao_ground_truth_tests PRIVATE
    HBAO_GROUND_TRUTH_TEST_WORK="${HBAO_GROUND_TRUTH_TEST_WORK}"
    HBAO_COURTYARD="${PROJECT_SOURCE_DIR}/Tests/Scenes/Courtyard/courtyard.gltf")
# Pure CPU (no Vulkan device is created): LeakSanitizer stays on under the asan preset.
gtest_discover_tests(hbao_ground_truth_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The tool end to end on the rasterised depth buffer (lavapipe), as HBAO+ sees it.
add_test(NAME GroundTruth.ToolComparesOnTheRasterisedDepth
         COMMAND hbao_ground_truth_tool --camera figure --width 96 --height 54 --rays 256
                 --directions 32 --steps 16 --no-cache --out ${HBAO_GROUND_TRUTH_TEST_WORK}/tool)
set_tests_properties(GroundTruth.ToolComparesOnTheRasterisedDepth PROPERTIES TIMEOUT 300
                     ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")

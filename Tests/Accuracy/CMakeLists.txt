# Accuracy: the halo and temporal-stability tests and the time-against-error benchmark, on the
# mini-engine's views, against the ray-traced ground truth and the converged estimator.
add_library(hbao_accuracy_tools STATIC AccuracyTools.cpp)
target_include_directories(hbao_accuracy_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hbao_accuracy_tools PUBLIC hbao_mini_engine_core hbao_compute_baselines
                      hbao_core_internal PRIVATE hbao_warnings)
target_compile_options(hbao_accuracy_tools PRIVATE -Wno-missing-field-initializers)

add_executable(hbao_accuracy_tests HaloTests.cpp TemporalStabilityTests.cpp)
target_link_libraries(hbao_accuracy_tests PRIVATE hbao_accuracy_tools hbao_ground_truth GTest::gtest
                      GTest::gtest_main hbao_warnings)
gtest_discover_tests(hbao_accuracy_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 900 ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")

# Run time against error (figures, not a test): plot_time_vs_error.py draws its JSON.
add_library(hbao_procedural_meshes STATIC ProceduralMeshes.cpp)
target_link_libraries(hbao_procedural_meshes PUBLIC hbao_gltf_scene PRIVATE hbao_warnings)
add_library(hbao_accuracy_views STATIC AccuracyViews.cpp)
target_include_directories(hbao_accuracy_views PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hbao_accuracy_views PUBLIC hbao_procedural_meshes hbao_mini_engine_core
                      hbao_accuracy_tools hbao_ground_truth CLI11::CLI11 PRIVATE hbao_warnings)
add_executable(hbao_accuracy_benchmark AccuracyBenchmark.cpp)
target_link_libraries(hbao_accuracy_benchmark PRIVATE hbao_accuracy_tools hbao_ground_truth
                      hbao_accuracy_views CLI11::CLI11 hbao_warnings)

# The quality presets fitted to the ground truth (figures, not a test: its quick run below is).
add_executable(hbao_calibrate Calibrate.cpp)
target_link_libraries(hbao_calibrate PRIVATE hbao_accuracy_tools hbao_ground_truth
                      hbao_accuracy_views hbao_reference CLI11::CLI11 hbao_warnings)
add_test(NAME AccuracyCalibration.QuickRunOnConvertedModelsFitsNoWorseThanTheOriginal
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/quick-calibration.sh $<TARGET_FILE:hbao_calibrate>
                 ${CMAKE_CURRENT_BINARY_DIR}/quick-calibration)
set_tests_properties(AccuracyCalibration.QuickRunOnConvertedModelsFitsNoWorseThanTheOriginal
                     PROPERTIES TIMEOUT 600 ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")

# The frontiers RESULTS.md and its plots draw (the lowest error within each time budget, and the
# budgets where HBAO+ is the lower), on made-up rows with known answers. Debian's python3 with
# python3-matplotlib, which plot_time_vs_error.py imports.
add_test(NAME AccuracyResults.FrontiersTakeTheLowestErrorWithinEachBudget
         COMMAND ${HBAO_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_frontiers.py)
set_tests_properties(AccuracyResults.FrontiersTakeTheLowestErrorWithinEachBudget PROPERTIES TIMEOUT 60)

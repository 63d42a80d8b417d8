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
add_executable(hbao_accuracy_benchmark AccuracyBenchmark.cpp)
target_link_libraries(hbao_accuracy_benchmark PRIVATE hbao_accuracy_tools hbao_ground_truth
                      hbao_procedural_meshes CLI11::CLI11 hbao_warnings)

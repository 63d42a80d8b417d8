# Numerical-stability stress tests of the Vulkan backend and the CPU reference: extreme depth
# ranges, MetersToViewSpaceUnits scales, NaN / Inf / out-of-range depths, huge and sub-pixel radii,
# viewports from 1x1 to 8192x8192. Lavapipe with the validation layer, like the Vulkan tests. The
# program prints a table of every case and its worst error at the end.
add_executable(hbao_stress_tests NumericalStressTests.cpp)
target_link_libraries(hbao_stress_tests PRIVATE hbao_vulkan hbao_vulkan_test_device
                      hbao_test_scenes hbao_reference GTest::gtest GTest::gtest_main hbao_warnings)
target_compile_options(hbao_stress_tests PRIVATE -Wno-missing-field-initializers)
if(HBAO_SANITIZE)
    # 4096x4096 is skipped under the sanitizers unless HBAO_STRESS_LARGE=1 (~110 s and ~11 GB
    # there); 8192x8192 always (it runs only with HBAO_STRESS_LARGE=1 in other builds).
    target_compile_definitions(hbao_stress_tests PRIVATE HBAO_STRESS_SANITIZED=1)
endif()
gtest_discover_tests(hbao_stress_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600 ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")

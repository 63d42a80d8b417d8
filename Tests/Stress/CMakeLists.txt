# Numerical-stability stress tests of the backends under test (Tests/Conformance: Vulkan on
# lavapipe with the validation layer, GL compute and fragment on llvmpipe with KHR_debug) and the
# CPU reference: extreme depth ranges, MetersToViewSpaceUnits scales, NaN / Inf / out-of-range
# depths, huge and sub-pixel radii, viewports from 1x1 to 8192x8192. The program prints a table of
# every case and its worst error at the end.
add_executable(hbao_stress_tests NumericalStressTests.cpp)
target_link_libraries(hbao_stress_tests PRIVATE hbao_backends_under_test hbao_test_scenes
                      hbao_reference GTest::gtest hbao_backend_suite_main hbao_warnings)
if(HBAO_SANITIZE)
    # 4096x4096 is skipped under the sanitizers unless HBAO_STRESS_LARGE=1 (~110 s and ~11 GB
    # there); 8192x8192 always (it runs only with HBAO_STRESS_LARGE=1 in other builds).
    target_compile_definitions(hbao_stress_tests PRIVATE HBAO_STRESS_SANITIZED=1)
endif()
# Under AddressSanitizer the default 256 MB quarantine held on to lavapipe's freed image memory:
# 8192x8192 of sky peaked at 16.8 GB resident and 4096x4096 at 9.2 GB, and CI's 24 GB machine
# killed one when CTest ran them side by side. With an 8 MB quarantine they peak at 4.0 and 1.7 GB
# (and run in half the time); use-after-free is still caught while the block is in the quarantine.
# The two also never run at the same time.
set(hbao_stress_env "${HBAO_VULKAN_TEST_ENV}")
if(HBAO_SANITIZE)
    set(hbao_stress_env
        "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:quarantine_size_mb=8:thread_local_quarantine_size_kb=64")
endif()
set(hbao_stress_large "*.Texture4096/*:*.Texture8192/*")
gtest_discover_tests(hbao_stress_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-${hbao_stress_large}"
                     PROPERTIES TIMEOUT 600 ENVIRONMENT_MODIFICATION "HBAO_ONE_TEST_PER_PROCESS=set:1"
                                ENVIRONMENT "${hbao_stress_env}")
gtest_discover_tests(hbao_stress_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${hbao_stress_large}"
                     PROPERTIES TIMEOUT 600 RESOURCE_LOCK hbao_stress_memory
                                ENVIRONMENT_MODIFICATION "HBAO_ONE_TEST_PER_PROCESS=set:1"
                                ENVIRONMENT "${hbao_stress_env}")

# Thousands of alternating RenderAO calls on one context of each backend: nothing created and no
# memory gained after warm-up, every frame equal to its own earlier round (SoakTests.cpp).
add_executable(hbao_soak_tests SoakTests.cpp)
target_link_libraries(hbao_soak_tests PRIVATE hbao_backends_under_test hbao_test_scenes
                      GTest::gtest hbao_backend_suite_main hbao_warnings)
if(HBAO_SANITIZE)
    target_compile_definitions(hbao_soak_tests PRIVATE HBAO_SOAK_SANITIZED=1)
endif()
# Each runs alone (RUN_SERIAL): the process's memory readings move with how the drivers' threads
# get scheduled, and beside other tests on a 2-core machine llvmpipe's GL path held 1.05 MB more
# at one reading than at the reading before, with nothing leaked.
gtest_discover_tests(hbao_soak_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE
                                ENVIRONMENT_MODIFICATION "HBAO_ONE_TEST_PER_PROCESS=set:1"
                                ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")

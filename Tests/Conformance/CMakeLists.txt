# The backends under test (BackendUnderTest.h): each backend's implementation lives beside its
# test device; Backends.cpp lists them.
add_library(hbao_backends_under_test STATIC Backends.cpp ../Vulkan/VulkanBackendUnderTest.cpp
            ../GL/GLBackendUnderTest.cpp)
target_include_directories(hbao_backends_under_test PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hbao_backends_under_test PUBLIC hbao_vulkan hbao_gl hbao_vulkan_test_device
                      hbao_gl_test_device hbao_reference GTest::gtest PRIVATE hbao_warnings)
target_compile_options(hbao_backends_under_test PRIVATE -Wno-missing-field-initializers)
# With the D3D12 backend built, the suites run on it too.
if(HBAO_BUILD_D3D12)
    target_link_libraries(hbao_backends_under_test PUBLIC hbao_d3d12_test_device)
    target_compile_definitions(hbao_backends_under_test PRIVATE HBAO_D3D12_BACKEND)
endif()

# main() of the suites that run on every backend: outside CTest, each backend's tests in a
# process of their own (OneBackendAProcess.cpp).
add_library(hbao_backend_suite_main STATIC OneBackendAProcess.cpp)
target_link_libraries(hbao_backend_suite_main PUBLIC hbao_backends_under_test GTest::gtest
                      PRIVATE hbao_warnings)

# One suite, every backend: each case on Vulkan, GL compute, GL with the fragment path forced and
# GL 3.2 (a real 3.2 context through Mesa's version override, which the GL backend under test sets
# in a process whose first GL test is a GL 3.2 one: CTest runs each test in its own process).
add_executable(hbao_conformance_tests ConformanceTests.cpp)
target_link_libraries(hbao_conformance_tests PRIVATE hbao_backends_under_test hbao_test_scenes
                      hbao_reference GTest::gtest hbao_backend_suite_main hbao_warnings)
# With the D3D shaders built, the suite also checks that every compute pass it runs is prebuilt.
if(HBAO_BUILD_D3D12)
    target_link_libraries(hbao_conformance_tests PRIVATE hbao_dxbc)
    target_compile_definitions(hbao_conformance_tests PRIVATE HBAO_DXBC_TABLE)
endif()
gtest_discover_tests(hbao_conformance_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600 ENVIRONMENT_MODIFICATION "HBAO_ONE_TEST_PER_PROCESS=set:1"
                                ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")

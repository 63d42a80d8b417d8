# The backends under test (BackendUnderTest.h): each backend's implementation lives beside its
# test device; Backends.cpp lists them.
add_library(hbao_backends_under_test STATIC Backends.cpp ../Vulkan/VulkanBackendUnderTest.cpp
            ../GL/GLBackendUnderTest.cpp)
target_include_directories(hbao_backends_under_test PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hbao_backends_under_test PUBLIC hbao_vulkan hbao_gl hbao_vulkan_test_device
                      hbao_gl_test_device hbao_reference PRIVATE hbao_warnings)
target_compile_options(hbao_backends_under_test PRIVATE -Wno-missing-field-initializers)

# One suite, every backend: each case on Vulkan, GL compute, GL with the fragment path forced and
# GL 3.2. Mesa's version override applies to every GL context of a process, so the GL 3.2 tests
# are registered apart, with the overrides set (GLSL 1.50, where the fragment path needs its three
# extensions).
set(hbao_gl32_env
    "HBAO_GL_TEST_CONTEXT=3.2;MESA_GL_VERSION_OVERRIDE=3.2;MESA_GLSL_VERSION_OVERRIDE=150")
add_executable(hbao_conformance_tests ConformanceTests.cpp)
target_link_libraries(hbao_conformance_tests PRIVATE hbao_backends_under_test hbao_test_scenes
                      hbao_reference GTest::gtest GTest::gtest_main hbao_warnings)
gtest_discover_tests(hbao_conformance_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-*/GL32_*:*/GL32"
                     PROPERTIES TIMEOUT 600 ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")
gtest_discover_tests(hbao_conformance_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "*/GL32_*:*/GL32"
                     PROPERTIES TIMEOUT 600 ENVIRONMENT "${HBAO_VULKAN_TEST_ENV};${hbao_gl32_env}")

# A headless OpenGL device for the GL backend's tests: a core-profile debug context on EGL's
# surfaceless platform (Mesa llvmpipe, or a GPU Mesa drives). Every GL entry point comes through
# eglGetProcAddress: only libEGL is linked, never libGL or libOpenGL.
find_package(OpenGL REQUIRED COMPONENTS EGL)

add_library(hbao_gl_test_device STATIC GLTestDevice.cpp)
target_include_directories(hbao_gl_test_device PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hbao_gl_test_device PUBLIC OpenGL::EGL PRIVATE hbao_warnings)

add_executable(hbao_gl_tests GLTestDeviceTests.cpp)
target_link_libraries(hbao_gl_tests PRIVATE hbao_gl_test_device GTest::gtest GTest::gtest_main
                      hbao_warnings)
# llvmpipe's LLVM JIT, like lavapipe's: leak detection off under AddressSanitizer.
gtest_discover_tests(hbao_gl_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300 ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")

# The GL backend's state restoration, refusals and entry-point loading, on both paths and on a
# real GL 3.2 context (GLSL 1.50, where the fragment path needs its three extensions: the test
# sets Mesa's version overrides itself). gtest_discover_tests writes a list-valued property as
# several arguments, so ENVIRONMENT keeps one variable (the sanitizer options, possibly empty,
# last) and the path or version comes through ENVIRONMENT_MODIFICATION.
add_executable(hbao_gl_context_tests GLContextTests.cpp)
target_link_libraries(hbao_gl_context_tests PRIVATE hbao_gl hbao_core_internal hbao_gl_test_device
                      hbao_test_scenes hbao_reference GTest::gtest GTest::gtest_main hbao_warnings)
gtest_discover_tests(hbao_gl_context_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300 ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")
gtest_discover_tests(hbao_gl_context_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "FragmentPath."
                     PROPERTIES TIMEOUT 300
                                ENVIRONMENT_MODIFICATION "HBAO_GL_TEST_PATH=set:fragment"
                                ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")
gtest_discover_tests(
    hbao_gl_context_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "GL32."
    PROPERTIES TIMEOUT 300
               ENVIRONMENT_MODIFICATION "HBAO_GL_TEST_CONTEXT=set:3.2"
               ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")

# The plugin on an OpenGL engine.
add_executable(hbao_gl_plugin_tests GLPluginTests.cpp)
target_link_libraries(hbao_gl_plugin_tests PRIVATE hbao_plugin hbao_gl_test_device
                      hbao_test_scenes GTest::gtest GTest::gtest_main hbao_warnings)
target_compile_definitions(hbao_gl_plugin_tests PRIVATE
    HBAO_CONFIG_DIR="${PROJECT_SOURCE_DIR}/Config"
    HBAO_PLUGIN_DESCRIPTOR="${PROJECT_SOURCE_DIR}/plugin.json")
gtest_discover_tests(hbao_gl_plugin_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300 ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")

# GL and Vulkan on the same input: within 2/255 everywhere.
add_executable(hbao_gl_vulkan_agreement_tests GLVulkanAgreementTests.cpp)
target_link_libraries(hbao_gl_vulkan_agreement_tests PRIVATE hbao_gl hbao_vulkan
                      hbao_gl_test_device hbao_vulkan_test_device hbao_test_scenes GTest::gtest
                      GTest::gtest_main hbao_warnings)
gtest_discover_tests(hbao_gl_vulkan_agreement_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300 ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")

# Steady state: no GL object made and no C++ allocation per RenderAO, on both paths.
add_executable(hbao_gl_steady_state_tests GLSteadyStateTests.cpp ../Vulkan/AllocationCounter.cpp)
target_include_directories(hbao_gl_steady_state_tests PRIVATE ../Vulkan)
target_link_libraries(hbao_gl_steady_state_tests PRIVATE hbao_gl hbao_gl_test_device
                      hbao_test_scenes GTest::gtest GTest::gtest_main hbao_warnings)
gtest_discover_tests(hbao_gl_steady_state_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300 ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")
gtest_discover_tests(hbao_gl_steady_state_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "FragmentPath."
                     PROPERTIES TIMEOUT 300
                                ENVIRONMENT_MODIFICATION "HBAO_GL_TEST_PATH=set:fragment"
                                ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")

# Out of memory at each allocation in turn (GL_OUT_OF_MEMORY injected through get-proc-address),
# on both paths.
add_executable(hbao_gl_allocation_failure_tests GLAllocationFailureTests.cpp)
target_link_libraries(hbao_gl_allocation_failure_tests PRIVATE hbao_gl hbao_gl_test_device
                      hbao_test_scenes GTest::gtest GTest::gtest_main hbao_warnings)
gtest_discover_tests(hbao_gl_allocation_failure_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600 ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")
gtest_discover_tests(hbao_gl_allocation_failure_tests DISCOVERY_TIMEOUT 60
                     TEST_PREFIX "FragmentPath."
                     PROPERTIES TIMEOUT 600
                                ENVIRONMENT_MODIFICATION "HBAO_GL_TEST_PATH=set:fragment"
                                ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")

# The OGRE integration's sample and tests: OGRE 1.12 on its GL3Plus render system, on an X display
# (CTest runs them under an Xvfb of their own: RunUnderXvfb.cmake).
if(NOT TARGET hbao_ogre)
    message(FATAL_ERROR "HBAO+: the OGRE integration's tests need OGRE 1.12. Install the Debian "
                        "package 'libogre-1.12-dev' (ThirdParty/install-packages.sh installs all).")
endif()

add_library(hbao_ogre_test_app STATIC OgreTestApp.cpp)
target_include_directories(hbao_ogre_test_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hbao_ogre_test_app PUBLIC hbao_ogre hbao_gltf_scene OgreMain
                      PRIVATE hbao_warnings)
target_compile_definitions(hbao_ogre_test_app PUBLIC
    HBAO_OGRE_COURTYARD="${PROJECT_SOURCE_DIR}/Tests/Scenes/Courtyard/courtyard.gltf"
    HBAO_OGRE_MEDIA_DIR="${HBAO_OGRE_MEDIA_DIR}"
    HBAO_OGRE_SAMPLE_MEDIA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/Media"
    HBAO_OGRE_PLUGIN_DIR="${HBAO_OGRE_PLUGIN_DIR}"
    HBAO_CONFIG_DIR="${PROJECT_SOURCE_DIR}/Config"
    HBAO_PLUGIN_DESCRIPTOR="${PROJECT_SOURCE_DIR}/plugin.json")

add_executable(hbao_ogre_sample OgreSample.cpp)
target_link_libraries(hbao_ogre_sample PRIVATE hbao_ogre_test_app PkgConfig::STB hbao_warnings)

add_executable(hbao_ogre_tests OgreIntegrationTests.cpp)
target_include_directories(hbao_ogre_tests PRIVATE ${PROJECT_SOURCE_DIR}/Source)
target_link_libraries(hbao_ogre_tests PRIVATE hbao_ogre_test_app hbao_reference OpenGL::GLX
                      GTest::gtest GTest::gtest_main hbao_warnings)
# Every test process on an Xvfb of its own (discovery too: listing needs no display, but one
# emulator serves both).
find_program(HBAO_XVFB Xvfb)
hbao_require_package(HBAO_XVFB "Xvfb" "xvfb")
set_target_properties(hbao_ogre_tests PROPERTIES CROSSCOMPILING_EMULATOR
                      ${CMAKE_CURRENT_SOURCE_DIR}/run-under-xvfb.sh)
gtest_discover_tests(hbao_ogre_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# The sample, as a user runs it: both frames and the AO written, and the frame with HBAO+ darker.
add_test(NAME OgreSample.WritesTheCourtyardWithAndWithoutHBAO
         COMMAND ${CMAKE_COMMAND} -DRUN=${CMAKE_CURRENT_SOURCE_DIR}/run-under-xvfb.sh
                 -DSAMPLE=$<TARGET_FILE:hbao_ogre_sample> -DCHECK=$<TARGET_FILE:hbao_ogre_png_check>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/sample-run
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/SampleTest.cmake)
set_tests_properties(OgreSample.WritesTheCourtyardWithAndWithoutHBAO PROPERTIES TIMEOUT 120)
if(HBAO_SANITIZE)
    target_sources(hbao_ogre_tests PRIVATE KeepModulesLoaded.cpp)
    target_sources(hbao_ogre_sample PRIVATE KeepModulesLoaded.cpp)
endif()

add_executable(hbao_ogre_png_check OgreSampleCheck.cpp)
target_link_libraries(hbao_ogre_png_check PRIVATE PkgConfig::STB hbao_warnings)

include(GoogleTest)

# Procedural scenes: exact ray-cast depth buffers in any projection convention.
add_library(hbao_test_scenes STATIC Scenes/ProceduralScene.cpp)
target_include_directories(hbao_test_scenes PUBLIC Scenes)
target_link_libraries(hbao_test_scenes PUBLIC hbao_reference glm::glm PRIVATE hbao_warnings)

add_executable(hbao_unit_tests
    Unit/BlurTests.cpp
    Unit/ConstantsTests.cpp
    Unit/HeaderTests.cpp
    Unit/JitterTests.cpp
    Unit/PassPlanTests.cpp
    Unit/PluginSettingsTests.cpp
    Unit/TargetLayoutTests.cpp
    Unit/ProjectionTests.cpp
    Unit/ReferenceFeatureTests.cpp
    Unit/ReferenceMathTests.cpp
    Unit/ValidationTests.cpp)
target_link_libraries(hbao_unit_tests PRIVATE hbao_test_scenes hbao_reference hbao_plugin
                      Vulkan::Headers nlohmann_json::nlohmann_json
                      GTest::gtest GTest::gtest_main hbao_warnings)
target_compile_definitions(hbao_unit_tests PRIVATE
    HBAO_SHADERS_DIR="${PROJECT_SOURCE_DIR}/Shaders"
    HBAO_GLSLANG_VALIDATOR="${HBAO_GLSLANG_VALIDATOR}"
    HBAO_CONFIG_DIR="${PROJECT_SOURCE_DIR}/Config"
    HBAO_PLUGIN_DESCRIPTOR="${PROJECT_SOURCE_DIR}/plugin.json"
    HBAO_README="${PROJECT_SOURCE_DIR}/README.md")
gtest_discover_tests(hbao_unit_tests DISCOVERY_TIMEOUT 60)

add_subdirectory(MiniEngine)

# The Vulkan backend's conformance tests: lavapipe (or the GPU present) with the validation layer.
add_executable(hbao_vulkan_tests Vulkan/VulkanConformanceTests.cpp Vulkan/VulkanTestDevice.cpp)
target_link_libraries(hbao_vulkan_tests PRIVATE hbao_vulkan hbao_test_scenes hbao_reference
                      GTest::gtest GTest::gtest_main hbao_warnings)
target_compile_options(hbao_vulkan_tests PRIVATE -Wno-missing-field-initializers)
gtest_discover_tests(hbao_vulkan_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

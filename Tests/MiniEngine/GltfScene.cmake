# The mini-engine's glTF 2.0 loader (GltfScene.h) and its tests. Included from
# Tests/MiniEngine/CMakeLists.txt, so CMAKE_CURRENT_SOURCE_DIR is Tests/MiniEngine; Tests/Fuzz
# includes it for the loader alone, which is found from this file's own folder.
#
# tinygltf is compiled into GltfScene.cpp (TINYGLTF_IMPLEMENTATION) rather than linked from
# Debian's libtinygltf.so, so it is built with this project's flags and sanitizers. Only its
# header is used: no stb (no image is ever decoded) and nlohmann/json for the JSON.
find_package(TinyGLTF CONFIG QUIET)
hbao_require_package(TinyGLTF_FOUND "TinyGLTF" "libtinygltf-dev")

add_library(hbao_gltf_scene STATIC ${CMAKE_CURRENT_LIST_DIR}/GltfScene.cpp)
target_include_directories(hbao_gltf_scene PUBLIC ${CMAKE_CURRENT_LIST_DIR})
# tinygltf's header as a system header: its own code is not held to -Werror.
target_include_directories(hbao_gltf_scene SYSTEM PRIVATE
                           $<TARGET_PROPERTY:TinyGLTF::TinyGLTF,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(hbao_gltf_scene PUBLIC glm::glm
                      PRIVATE nlohmann_json::nlohmann_json hbao_warnings)
# Tests/Fuzz includes this file for the loader alone.
if(HBAO_FUZZ)
    return()
endif()

# The tests read assimp's glTF test models (Debian's assimp-testmodels), bad files among them.
set(HBAO_ASSIMP_MODELS_DIR /usr/share/assimp/models)
if(EXISTS ${HBAO_ASSIMP_MODELS_DIR}/glTF2/BoxTextured-glTF/BoxTextured.gltf)
    set(HBAO_ASSIMP_MODELS_FOUND TRUE)
endif()
hbao_require_package(HBAO_ASSIMP_MODELS_FOUND "assimp's glTF test models" "assimp-testmodels")

set(HBAO_GLTF_TEST_WORK_DIR ${CMAKE_CURRENT_BINARY_DIR}/gltf_test_work)
file(MAKE_DIRECTORY ${HBAO_GLTF_TEST_WORK_DIR})
add_executable(hbao_gltf_tests ${CMAKE_CURRENT_SOURCE_DIR}/GltfSceneTests.cpp)
target_link_libraries(hbao_gltf_tests PRIVATE hbao_gltf_scene nlohmann_json::nlohmann_json
                      GTest::gtest GTest::gtest_main hbao_warnings)
target_compile_definitions(hbao_gltf_tests PRIVATE
    HBAO_ASSIMP_MODELS_DIR="${HBAO_ASSIMP_MODELS_DIR}"
    HBAO_GLTF_TEST_WORK_DIR="${HBAO_GLTF_TEST_WORK_DIR}")
gtest_discover_tests(hbao_gltf_tests DISCOVERY_TIMEOUT 60)

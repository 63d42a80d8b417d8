# The main job: renders a built-in scene and runs HBAO+ on it, writing PNGs.
add_executable(hbao_mini_engine main.cpp PngWriter.cpp SceneCatalog.cpp)
target_link_libraries(hbao_mini_engine PRIVATE hbao_test_scenes hbao_reference CLI11::CLI11
                      PkgConfig::STB hbao_warnings)

# The main job must keep working: a small run of it is a test too.
add_test(NAME MiniEngine.WritesTheAOImage
         COMMAND hbao_mini_engine --width 96 --height 64 --out ${CMAKE_CURRENT_BINARY_DIR}/smoke)
add_test(NAME MiniEngine.RefusesAnUnknownScene
         COMMAND hbao_mini_engine --scene no-such-scene --out ${CMAKE_CURRENT_BINARY_DIR}/smoke)
set_tests_properties(MiniEngine.RefusesAnUnknownScene PROPERTIES WILL_FAIL TRUE)

# The glTF loader and its tests (bad files among them).
include(GltfScene.cmake)

# The mini-engine: a small Vulkan renderer of glTF scenes that drives HBAO+ through the plugin,
# its command line (the project's main job) and the automated scene tests.

# The glTF loader and its tests (bad files among them).
include(GltfScene.cmake)

set(HBAO_MINI_SPIRV ${CMAKE_CURRENT_BINARY_DIR}/spirv)
file(MAKE_DIRECTORY ${HBAO_MINI_SPIRV})
set(HBAO_MINI_SHADER_HEADERS)
foreach(shader Scene.vert Scene.frag)
    string(REPLACE "." "_" symbol ${shader})
    string(REPLACE "Scene_vert" "SceneVert" symbol ${symbol})
    string(REPLACE "Scene_frag" "SceneFrag" symbol ${symbol})
    add_custom_command(
        OUTPUT ${HBAO_MINI_SPIRV}/${shader}.h
        COMMAND ${HBAO_GLSLANG_VALIDATOR} -V --target-env vulkan1.1 --vn kSpirv_${symbol}
                -o ${HBAO_MINI_SPIRV}/${shader}.h ${CMAKE_CURRENT_SOURCE_DIR}/Shaders/${shader}
        DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Shaders/${shader}
                ${CMAKE_CURRENT_SOURCE_DIR}/Shaders/SceneDraw.glsl
        VERBATIM)
    list(APPEND HBAO_MINI_SHADER_HEADERS ${HBAO_MINI_SPIRV}/${shader}.h)
endforeach()

add_library(hbao_mini_engine_core STATIC CommandLine.cpp FrameEngine.cpp MiniEngine.cpp PngReader.cpp PngWriter.cpp
            RenderDevice.cpp SceneRenderer.cpp ViewCamera.cpp ${HBAO_MINI_SHADER_HEADERS})
target_include_directories(hbao_mini_engine_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${HBAO_MINI_SPIRV})
target_link_libraries(hbao_mini_engine_core PUBLIC hbao_gltf_scene hbao_plugin
                      Vulkan::Vulkan glm::glm PRIVATE PkgConfig::STB hbao_warnings)
target_compile_options(hbao_mini_engine_core PRIVATE -Wno-missing-field-initializers)
target_compile_definitions(hbao_mini_engine_core PRIVATE
    HBAO_BUNDLED_SCENE="${PROJECT_SOURCE_DIR}/Tests/Scenes/Courtyard/courtyard.gltf"
    HBAO_CONFIG_DIR="${PROJECT_SOURCE_DIR}/Config"
    HBAO_PLUGIN_DESCRIPTOR="${PROJECT_SOURCE_DIR}/plugin.json")

# The windowed mode: WindowedMode.cpp for both RHIs, a presenter each (WindowPresenter.h). Debian's
# libimgui.a has the GLFW, Vulkan and OpenGL3 backends (the last with its own GL loader) built in.
add_executable(hbao_mini_engine main.cpp HeadlessRun.cpp WindowedMode.cpp
               VulkanWindowPresenter.cpp GLWindowPresenter.cpp)
target_link_libraries(hbao_mini_engine PRIVATE hbao_mini_engine_core hbao_mini_gl_renderer
                      CLI11::CLI11 PkgConfig::IMGUI
                      glfw hbao_warnings)
target_compile_options(hbao_mini_engine PRIVATE -Wno-missing-field-initializers)
# Debian's imgui.pc names the include folder but not its backends/ subfolder.
target_include_directories(hbao_mini_engine SYSTEM PRIVATE /usr/include/imgui/backends)

# The main job must keep working: a small run of it, under the validation layer (and on OpenGL
# with KHR_debug output: a GL error or warning fails it, exit 3), is a test too.
add_test(NAME MiniEngine.RendersTheBundledScene
         COMMAND hbao_mini_engine --validation --width 160 --height 90 --frames 2
                 --out ${CMAKE_CURRENT_BINARY_DIR}/smoke)
set_tests_properties(MiniEngine.RendersTheBundledScene PROPERTIES TIMEOUT 300
                     ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")
add_test(NAME MiniEngine.RendersTheBundledSceneOnGL
         COMMAND hbao_mini_engine --rhi gl --width 160 --height 90 --frames 2
                 --out ${CMAKE_CURRENT_BINARY_DIR}/smoke-gl)
set_tests_properties(MiniEngine.RendersTheBundledSceneOnGL PROPERTIES TIMEOUT 300
                     ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")

# A frame that outlasts the wait for it stops the run with an error and frees nothing: the GPU is
# still executing it, and freeing its command buffer crashes lavapipe's queue thread. A 1 ms wait
# for a 1024x1024 frame runs out every time.
add_test(NAME MiniEngine.GpuTimeoutStopsCleanly
         COMMAND ${CMAKE_COMMAND} -DENGINE=$<TARGET_FILE:hbao_mini_engine>
                 "-DARGS=--width|1024|--height|1024|--gpu-timeout|0.001|--out|${CMAKE_CURRENT_BINARY_DIR}/timeout"
                 "-DEXPECT=has not finished the 1024x1024 frame after 0.001 s \\(--gpu-timeout\\)"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectCleanFailure.cmake)
set_tests_properties(MiniEngine.GpuTimeoutStopsCleanly PROPERTIES TIMEOUT 150
                     ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")

# The largest frame the README states, 8192x8192: a minute or more and about 10 GB on lavapipe, so
# only with `ctest -C Large -R MiniEngine.Large` (a test with CONFIGURATIONS runs under those
# alone).
add_test(NAME MiniEngine.Large.Renders8192x8192 CONFIGURATIONS Large
         COMMAND hbao_mini_engine --width 8192 --height 8192
                 --out ${CMAKE_CURRENT_BINARY_DIR}/large)
set_tests_properties(MiniEngine.Large.Renders8192x8192 PROPERTIES TIMEOUT 1200 RUN_SERIAL ON
                     ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")

# The readback's allocation limit and the frame wait's growth (MiniEngineLimitsTests.cpp); the
# command line's camera (CommandLineCameraTests.cpp).
add_executable(hbao_mini_engine_tests MiniEngineLimitsTests.cpp CommandLineCameraTests.cpp)
target_link_libraries(hbao_mini_engine_tests PRIVATE hbao_mini_engine_core GTest::gtest
                      GTest::gtest_main hbao_warnings)
gtest_discover_tests(hbao_mini_engine_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300 ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")

# Bad input: every malformed glTF of Debian's assimp-testmodels, a truncated .glb, a zero-byte
# file, a missing path and bad options each end with a clear error and a non-zero exit, never a
# crash, a hang or a validation message. The phrases are the loader's (GltfScene.cpp).
set(HBAO_ASSIMP_GLTF2 /usr/share/assimp/models/glTF2)
set(HBAO_BAD_INPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/bad-input)
file(MAKE_DIRECTORY ${HBAO_BAD_INPUT_DIR})
file(WRITE ${HBAO_BAD_INPUT_DIR}/empty.glb "")
execute_process(COMMAND head -c 3000 ${HBAO_ASSIMP_GLTF2}/2CylinderEngine-glTF-Binary/2CylinderEngine.glb
                OUTPUT_FILE ${HBAO_BAD_INPUT_DIR}/truncated.glb)
function(hbao_bad_input name expect)
    # "|" separates the arguments: a ";" would not survive add_test.
    string(REPLACE ";" "|" args "${ARGN}")
    add_test(NAME MiniEngine.BadInput.${name}
             COMMAND ${CMAKE_COMMAND} -DENGINE=$<TARGET_FILE:hbao_mini_engine>
                     "-DARGS=--validation|--width|64|--height|36|--out|${HBAO_BAD_INPUT_DIR}/out|${args}"
                     "-DEXPECT=${expect}" -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectCleanFailure.cmake)
    set_tests_properties(MiniEngine.BadInput.${name} PROPERTIES TIMEOUT 150
                         ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")
endfunction()

set(bad ${HBAO_ASSIMP_GLTF2})
hbao_bad_input(IndexOutOfRange "index 255 .* is out of range, the primitive has 24 vertices"
               --scene ${bad}/IndexOutOfRange/IndexOutOfRange.gltf)
hbao_bad_input(AllIndicesOutOfRange "36 of its 36 indices are out of range"
               --scene ${bad}/IndexOutOfRange/AllIndicesOutOfRange.gltf)
hbao_bad_input(MissingBin "buffer 0: its file \"BoxTextured0.bin\" is missing"
               --scene ${bad}/MissingBin/BoxTextured.gltf)
hbao_bad_input(WrongTypeArray "meshes\\[0\\].primitives: expected an array"
               --scene ${bad}/wrongTypes/badArray.gltf)
hbao_bad_input(WrongTypeExtension "KHR_texture_transform: expected an object"
               --scene ${bad}/wrongTypes/badExtension.gltf)
hbao_bad_input(WrongTypeNumber "normalTexture.scale: expected a number"
               --scene ${bad}/wrongTypes/badNumber.gltf)
hbao_bad_input(WrongTypeObject "pbrMetallicRoughness: expected an object, found an array"
               --scene ${bad}/wrongTypes/badObject.gltf)
hbao_bad_input(WrongTypeString "scenes\\[0\\].name: expected a string"
               --scene ${bad}/wrongTypes/badString.gltf)
hbao_bad_input(WrongTypeUint "baseColorTexture.index: expected an index"
               --scene ${bad}/wrongTypes/badUint.gltf)
hbao_bad_input(SchemaFailure "scene: expected an index .*\"hello\""
               --scene ${bad}/SchemaFailures/sceneWrongType.gltf)
hbao_bad_input(BoxWithInfinites "has a non-finite position"
               --scene ${bad}/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb)
hbao_bad_input(RecursiveNodes "the node hierarchy has a cycle"
               --scene ${bad}/RecursiveNodes/RecursiveNodes.gltf)
hbao_bad_input(NoScene "the file has no scene to render" --scene ${bad}/TestNoRootNode/NoScene.gltf)
hbao_bad_input(IncorrectVertexArrays "needs a multiple of 3 vertices, it has 35"
               --scene ${bad}/IncorrectVertexArrays/Cube.gltf)
hbao_bad_input(RequiredDraco "requires the extension \"KHR_draco_mesh_compression\""
               --scene ${bad}/draco/2CylinderEngine.gltf)
hbao_bad_input(TruncatedGlb "truncated glTF binary: the file ends inside the JSON chunk"
               --scene ${HBAO_BAD_INPUT_DIR}/truncated.glb)
hbao_bad_input(ZeroByteFile "the file is empty \\(0 bytes\\)" --scene ${HBAO_BAD_INPUT_DIR}/empty.glb)
hbao_bad_input(MissingPath "no-such-scene.gltf: no such file"
               --scene ${HBAO_BAD_INPUT_DIR}/no-such-scene.gltf)
hbao_bad_input(UnknownCamera "--camera nowhere: the scene has no such camera" --camera nowhere)
hbao_bad_input(EyeWithoutTarget "--eye needs --target" --eye 0,1,2)
hbao_bad_input(EyeAtTarget "--eye 0,3,-8 --target 0,3,-8: the camera needs a target apart"
               --eye 0,3,-8 --target 0,3,-8)
hbao_bad_input(BadExecValue "--exec \"r.HBAO.Radius -1\"" --exec "r.HBAO.Radius -1")
hbao_bad_input(UnknownExecVariable "r.HBAO.NoSuchThing" --exec "r.HBAO.NoSuchThing 1")
hbao_bad_input(BadCvarOverride "r.HBAO.Bias" -cvar r.HBAO.Bias=2)
hbao_bad_input(EmptyCvarValue "-cvar r.HBAO.Radius=: r.HBAO.Radius: '' is not accepted"
               -cvar r.HBAO.Radius=)
# Files that are not regular files: a FIFO would block the engine until something wrote to it, a
# folder would read as an empty file.
file(REMOVE ${HBAO_BAD_INPUT_DIR}/config.fifo ${HBAO_BAD_INPUT_DIR}/scene.fifo)
execute_process(COMMAND mkfifo ${HBAO_BAD_INPUT_DIR}/config.fifo ${HBAO_BAD_INPUT_DIR}/scene.fifo
                COMMAND_ERROR_IS_FATAL ANY)
file(WRITE ${HBAO_BAD_INPUT_DIR}/misplaced.ini "[OtherSettings]\nr.HBAO.Radius = 2\n")
hbao_bad_input(ConfigIsAFifo "config.fifo: is not a regular file \\(a FIFO\\)"
               --config ${HBAO_BAD_INPUT_DIR}/config.fifo)
hbao_bad_input(ConfigIsAFolder "bad-input: is not a regular file \\(a folder\\)"
               --config ${HBAO_BAD_INPUT_DIR})
hbao_bad_input(ConfigKeyOutsideSystemSettings
               "misplaced.ini:2: r.HBAO.Radius is in \\[OtherSettings\\], not in \\[SystemSettings\\]"
               --config ${HBAO_BAD_INPUT_DIR}/misplaced.ini)
hbao_bad_input(SceneIsAFifo "scene.fifo: is not a regular file" --scene ${HBAO_BAD_INPUT_DIR}/scene.fifo)
hbao_bad_input(BadWidth "--width" --width 0)
# The courtyard one folder below its buffer: refused as a scene reading outside its folder, and
# rendered with --allow-files-outside-scene-folder.
set(HBAO_COURTYARD_DIR ${PROJECT_SOURCE_DIR}/Tests/Scenes/Courtyard)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${HBAO_COURTYARD_DIR}/courtyard.gltf)
file(READ ${HBAO_COURTYARD_DIR}/courtyard.gltf courtyard_gltf)
string(REPLACE "\"courtyard.bin\"" "\"../courtyard.bin\"" courtyard_gltf "${courtyard_gltf}")
file(WRITE ${HBAO_BAD_INPUT_DIR}/outside/courtyard.gltf "${courtyard_gltf}")
file(COPY ${HBAO_COURTYARD_DIR}/courtyard.bin DESTINATION ${HBAO_BAD_INPUT_DIR})
hbao_bad_input(BufferOutsideTheSceneFolder
               "buffers\\[0\\].uri: \"../courtyard.bin\" leads outside the scene's folder .*--allow-files-outside-scene-folder"
               --scene ${HBAO_BAD_INPUT_DIR}/outside/courtyard.gltf)
add_test(NAME MiniEngine.RendersABufferOutsideTheSceneFolderWhenAllowed
         COMMAND hbao_mini_engine --validation --width 64 --height 36
                 --scene ${HBAO_BAD_INPUT_DIR}/outside/courtyard.gltf
                 --allow-files-outside-scene-folder --out ${HBAO_BAD_INPUT_DIR}/outside-allowed)
add_test(NAME MiniEngine.RendersACommandLineCamera
         COMMAND sh -c "out=$(\"$0\" \"$@\" 2>&1); status=$?; echo \"$out\"; [ $status -eq 0 ] && echo \"$out\" | grep -q 'camera command line'"
                 $<TARGET_FILE:hbao_mini_engine> --validation --width 64 --height 36
                 --eye 1,3,-8 --target 0,1,4 --up 0,1,0 --fovy 50
                 --out ${HBAO_BAD_INPUT_DIR}/command-line-camera)
set_tests_properties(MiniEngine.RendersACommandLineCamera PROPERTIES TIMEOUT 150
                     ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")
set_tests_properties(MiniEngine.RendersABufferOutsideTheSceneFolderWhenAllowed PROPERTIES
                     TIMEOUT 150 ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")
hbao_bad_input(UnknownRhi "--rhi" --rhi metal)

# A camera whose projection the library refuses (a field of view so narrow that its focal
# length overflows a float) is named in the error; cameras of very large and very small worlds
# are accepted.
set(HBAO_CAMERA_ONLY_GLTF "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"camera\":0}],\"cameras\":[{\"type\":\"perspective\",\"name\":\"@NAME@\",\"perspective\":{\"yfov\":@YFOV@,\"znear\":@ZNEAR@,\"zfar\":@ZFAR@}}]}")
foreach(camera "needle|1e-40|0.1|10" "huge|1|1e6|1e9" "tiny|1|1e-6|1e-3")
    string(REPLACE "|" ";" fields "${camera}")
    list(GET fields 0 NAME)
    list(GET fields 1 YFOV)
    list(GET fields 2 ZNEAR)
    list(GET fields 3 ZFAR)
    string(CONFIGURE "${HBAO_CAMERA_ONLY_GLTF}" text @ONLY)
    file(WRITE ${HBAO_BAD_INPUT_DIR}/camera-${NAME}.gltf "${text}")
endforeach()
hbao_bad_input(RefusedProjectionNamesTheCamera
               "camera \"needle\" \\(glTF camera 0 of node 0, --camera needle\\): InvalidProjectionMatrix"
               --scene ${HBAO_BAD_INPUT_DIR}/camera-needle.gltf --camera needle)
foreach(world huge tiny)
    add_test(NAME MiniEngine.RendersACameraOfA${world}World
             COMMAND hbao_mini_engine --validation --width 64 --height 36
                     --scene ${HBAO_BAD_INPUT_DIR}/camera-${world}.gltf
                     --out ${HBAO_BAD_INPUT_DIR}/camera-${world})
    set_tests_properties(MiniEngine.RendersACameraOfA${world}World PROPERTIES TIMEOUT 150
                         ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")
endforeach()

# A scene with zero-length normals renders, its normals rebuilt from the faces, and the main job
# says so (the loader's repairs are warnings, GltfSceneRepairs.* checks the normals).
add_test(NAME MiniEngine.RendersASceneWithRepairedNormalsAndSaysSo
         COMMAND sh -c "out=$(\"$0\" \"$@\" 2>&1); status=$?; echo \"$out\"; [ $status -eq 0 ] && echo \"$out\" | grep -q 'zero-length normal .*rebuilt from the faces around them'"
                 $<TARGET_FILE:hbao_mini_engine> --validation --width 64 --height 36
                 --scene ${bad}/BoxBadNormals-glTF-Binary/BoxBadNormals.glb
                 --out ${HBAO_BAD_INPUT_DIR}/repaired-normals)
set_tests_properties(MiniEngine.RendersASceneWithRepairedNormalsAndSaysSo PROPERTIES TIMEOUT 150
                     ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")

# A scene with no geometry renders, and its AO is 1 everywhere (the scene tests' empty-scene case
# checks the image); here the main job must succeed on it.
add_test(NAME MiniEngine.RendersASceneWithoutGeometry
         COMMAND hbao_mini_engine --validation --width 64 --height 36
                 --scene ${bad}/TestNoRootNode/SceneWithoutNodes.gltf
                 --out ${HBAO_BAD_INPUT_DIR}/empty-scene)
set_tests_properties(MiniEngine.RendersASceneWithoutGeometry PROPERTIES TIMEOUT 150
                     ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")

# The OpenGL twin of SceneRenderer (for --rhi gl): the same scene, matrices and lighting drawn
# with GLSL 4.50 shaders (Shaders/SceneGL.vert, .frag), embedded into a generated header as raw
# string literals. The embedding runs at configure time; editing a shader re-runs it.
set(HBAO_MINI_GLSL ${CMAKE_CURRENT_BINARY_DIR}/glsl)
set(HBAO_MINI_GLSL_TEXT "// Generated by Tests/MiniEngine/CMakeLists.txt from Shaders/SceneGL.*.\n#pragma once\n")
foreach(shader SceneGL.vert SceneGL.frag)
    file(READ ${CMAKE_CURRENT_SOURCE_DIR}/Shaders/${shader} body)
    string(REPLACE "SceneGL.vert" "kSceneGLVert" symbol ${shader})
    string(REPLACE "SceneGL.frag" "kSceneGLFrag" symbol ${symbol})
    string(APPEND HBAO_MINI_GLSL_TEXT
           "inline constexpr char ${symbol}[] = R\"sceneglsl(${body})sceneglsl\";\n")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
                 ${CMAKE_CURRENT_SOURCE_DIR}/Shaders/${shader})
endforeach()
file(WRITE ${HBAO_MINI_GLSL}/SceneGL.glsl.h.new "${HBAO_MINI_GLSL_TEXT}")
configure_file(${HBAO_MINI_GLSL}/SceneGL.glsl.h.new ${HBAO_MINI_GLSL}/SceneGL.glsl.h COPYONLY)

add_library(hbao_mini_gl_renderer STATIC GLSceneRenderer.cpp GLMiniEngine.cpp)
target_include_directories(hbao_mini_gl_renderer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${HBAO_MINI_GLSL})
target_link_libraries(hbao_mini_gl_renderer PUBLIC hbao_gl_test_device hbao_gltf_scene
                      hbao_mini_engine_core glm::glm PRIVATE hbao_warnings)

# GLSceneRenderer against SceneRenderer (llvmpipe against lavapipe) on the courtyard, its second
# depth layer and its resize.
add_executable(hbao_mini_gl_renderer_tests GLSceneRendererTests.cpp)
target_link_libraries(hbao_mini_gl_renderer_tests PRIVATE hbao_mini_gl_renderer GTest::gtest
                      GTest::gtest_main hbao_warnings)
target_compile_options(hbao_mini_gl_renderer_tests PRIVATE -Wno-missing-field-initializers)
gtest_discover_tests(hbao_mini_gl_renderer_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300 ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")

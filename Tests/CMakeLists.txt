include(GoogleTest)

# The plugin's own tests, also built alone under ThreadSanitizer (the registry is shared between
# the engine's threads and the render thread).
add_executable(hbao_plugin_tests Unit/PluginDescriptorTests.cpp Unit/PluginRegistryTests.cpp
               Unit/PluginSettingsTests.cpp Unit/PluginStartupTests.cpp)
target_link_libraries(hbao_plugin_tests PRIVATE hbao_plugin nlohmann_json::nlohmann_json
                      GTest::gtest GTest::gtest_main hbao_warnings)
target_compile_definitions(hbao_plugin_tests PRIVATE
    HBAO_CONFIG_DIR="${PROJECT_SOURCE_DIR}/Config"
    HBAO_PLUGIN_DESCRIPTOR="${PROJECT_SOURCE_DIR}/plugin.json"
    HBAO_README="${PROJECT_SOURCE_DIR}/README.md"
    HBAO_CALIBRATION_JSON="${PROJECT_SOURCE_DIR}/Tests/Accuracy/Results/lavapipe/calibration.json"
    HBAO_TEST_PLUGIN_D3D12=$<TARGET_EXISTS:hbao_d3d12>)
gtest_discover_tests(hbao_plugin_tests DISCOVERY_TIMEOUT 60)
# plugin.json against its JSON schema, with a standard validator: Debian's python3-jsonschema,
# so Debian's interpreter (another python3 earlier on PATH need not have the module).
find_program(HBAO_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
hbao_require_package(HBAO_DEBIAN_PYTHON3 "/usr/bin/python3" "python3")
add_test(NAME PluginDescriptor.MatchesItsSchema
         COMMAND ${HBAO_DEBIAN_PYTHON3} -c
                 "import json, sys, jsonschema; jsonschema.validate(json.load(open(sys.argv[1])), json.load(open(sys.argv[2])))"
                 ${PROJECT_SOURCE_DIR}/plugin.json ${PROJECT_SOURCE_DIR}/Plugin/plugin.schema.json)
if(HBAO_SANITIZE_THREAD)
    return()
endif()

# Layering: no include goes up a layer (Source/, then Plugin/ on the installed headers only, then
# Tests/, the mini-engine on the plugin and the public API only). The check also runs on a planted
# tree with one upward include per rule: it must fail there and name every one by file:line.
set(HBAO_LAYERING_CHECK ${HBAO_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/Layering/CheckLayering.py)
add_test(NAME Layering.NoIncludeGoesUpALayer COMMAND ${HBAO_LAYERING_CHECK} ${PROJECT_SOURCE_DIR})
add_test(NAME Layering.CheckFailsOnPlantedUpwardIncludes
         COMMAND ${HBAO_LAYERING_CHECK} ${CMAKE_CURRENT_SOURCE_DIR}/Layering/Planted)
set_tests_properties(Layering.CheckFailsOnPlantedUpwardIncludes PROPERTIES WILL_FAIL TRUE)
add_test(NAME Layering.CheckNamesEveryPlantedUpwardInclude
         COMMAND ${HBAO_LAYERING_CHECK} ${CMAKE_CURRENT_SOURCE_DIR}/Layering/Planted)
set_tests_properties(Layering.CheckNamesEveryPlantedUpwardInclude PROPERTIES PASS_REGULAR_EXPRESSION
    "Source/Core/Upward.cpp:4:.*Upward.cpp:5:.*Upward.cpp:6:.*Plugin/Source/Plugin.cpp:3:.*Plugin.cpp:5:.*Plugin.cpp:6:.*Tests/MiniEngine/Engine.h:4:.*Engine.h:5:.*Engine.h:6:.*\n9 include")

# Procedural scenes: exact ray-cast depth buffers in any projection convention.
add_library(hbao_test_scenes STATIC Scenes/ProceduralScene.cpp)
target_include_directories(hbao_test_scenes PUBLIC Scenes)
target_link_libraries(hbao_test_scenes PUBLIC hbao_reference glm::glm PRIVATE hbao_warnings)

add_executable(hbao_unit_tests
    Unit/BackendContractTests.cpp
    Unit/BlurTests.cpp
    Unit/ConstantsTests.cpp
    Unit/HeaderTests.cpp
    Unit/JitterTests.cpp
    Unit/PassPlanTests.cpp
    Unit/TargetLayoutTests.cpp
    Unit/ProjectionTests.cpp
    Unit/ReferenceFeatureTests.cpp
    Unit/ReferenceMathTests.cpp
    Unit/ValidationTests.cpp)
target_link_libraries(hbao_unit_tests PRIVATE hbao_test_scenes hbao_reference
                      Vulkan::Headers
                      GTest::gtest GTest::gtest_main hbao_warnings)
target_compile_definitions(hbao_unit_tests PRIVATE
    HBAO_SHADERS_DIR="${PROJECT_SOURCE_DIR}/Shaders"
    HBAO_GLSLANG_VALIDATOR="${HBAO_GLSLANG_VALIDATOR}")
gtest_discover_tests(hbao_unit_tests DISCOVERY_TIMEOUT 60)

# Every test that runs on lavapipe: its LLVM JIT keeps allocations LeakSanitizer cannot
# symbolise, so leak detection is off for those (every other sanitizer check stays on).
set(HBAO_VULKAN_TEST_ENV "")
if(HBAO_SANITIZE)
    set(HBAO_VULKAN_TEST_ENV "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
add_subdirectory(Scenes/Courtyard)
add_subdirectory(MiniEngine)
add_subdirectory(SceneTests)
add_subdirectory(GroundTruth)
add_subdirectory(Stress)
add_subdirectory(GL)
add_subdirectory(Engines/Ogre)

# Packaging: an engine's CMake finds the installed plugin with find_package. Not in sanitizer
# builds: their libraries need the sanitizer runtime, which an engine's build does not link.
if(NOT HBAO_SANITIZE)
add_test(NAME Packaging.ConsumerBuildsAgainstTheInstalledPackage
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
                 -P ${PROJECT_SOURCE_DIR}/Tests/Consumer/RunConsumer.cmake)
set_tests_properties(Packaging.ConsumerBuildsAgainstTheInstalledPackage PROPERTIES TIMEOUT 300)
endif()

# The Vulkan backend's own tests: lavapipe (or the GPU present) with the validation layer.
set(HBAO_TEST_SPIRV ${CMAKE_CURRENT_BINARY_DIR}/test_spirv)
file(MAKE_DIRECTORY ${HBAO_TEST_SPIRV})
foreach(shader WriteSamples ReadSamples)
    add_custom_command(
        OUTPUT ${HBAO_TEST_SPIRV}/${shader}.h
        COMMAND ${HBAO_GLSLANG_VALIDATOR} -V --target-env vulkan1.1 --vn kSpirv_${shader}
                -o ${HBAO_TEST_SPIRV}/${shader}.h ${CMAKE_CURRENT_SOURCE_DIR}/Vulkan/${shader}.comp
        DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Vulkan/${shader}.comp
        VERBATIM)
endforeach()
add_library(hbao_vulkan_test_device STATIC Vulkan/VulkanTestDevice.cpp
            ${HBAO_TEST_SPIRV}/WriteSamples.h ${HBAO_TEST_SPIRV}/ReadSamples.h)
target_include_directories(hbao_vulkan_test_device PUBLIC Vulkan PRIVATE ${HBAO_TEST_SPIRV})
target_link_libraries(hbao_vulkan_test_device PUBLIC Vulkan::Vulkan PRIVATE hbao_warnings)
target_compile_options(hbao_vulkan_test_device PRIVATE -Wno-missing-field-initializers)

add_executable(hbao_vulkan_tests Vulkan/PluginLifecycleTests.cpp Vulkan/VulkanContextTests.cpp
               Vulkan/VulkanSteadyStateTests.cpp Vulkan/VulkanAllocationFailureTests.cpp
               Vulkan/AllocationCounter.cpp)
target_link_libraries(hbao_vulkan_tests PRIVATE hbao_vulkan hbao_core_internal
                      hbao_vulkan_test_device hbao_plugin hbao_test_scenes hbao_reference
                      GTest::gtest GTest::gtest_main hbao_warnings)
target_compile_options(hbao_vulkan_tests PRIVATE -Wno-missing-field-initializers)
target_compile_definitions(hbao_vulkan_tests PRIVATE
    HBAO_CONFIG_DIR="${PROJECT_SOURCE_DIR}/Config"
    HBAO_PLUGIN_DESCRIPTOR="${PROJECT_SOURCE_DIR}/plugin.json")
# Under AddressSanitizer, lavapipe's LLVM JIT keeps a few allocations until exit in code the
# sanitizer cannot symbolise (so no suppression can name it); leak detection is off for these
# tests only. The unit tests keep it on for everything of ours that runs without a driver.
gtest_discover_tests(hbao_vulkan_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600 ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")

# The D3D12 shaders (Shaders/D3D) on native D3D12, libvkd3d-utils over lavapipe, against the
# reference. vkd3d's headers need NOMINMAX and, for the methods that return a struct,
# WIDL_EXPLICIT_AGGREGATE_RETURNS.
if(HBAO_BUILD_D3D12)
    # The test device and the backend under test (BackendUnderTest.h) of the D3D12 context.
    include(D3D12/D3D12TestDevice.cmake)

    add_executable(hbao_d3d12_shader_tests D3D12/D3D12ShaderTests.cpp)
    target_link_libraries(hbao_d3d12_shader_tests PRIVATE hbao_d3d12_test_device hbao_dxbc
                          hbao_test_scenes hbao_reference GTest::gtest GTest::gtest_main
                          hbao_warnings)
    # The context's own behaviour: arguments, bad input, views and states, calls in flight,
    # steady state (with the allocation counter), timings and Release; and the plugin on a D3D12
    # engine.
    add_executable(hbao_d3d12_tests D3D12/D3D12ContextTests.cpp D3D12/D3D12PluginTests.cpp
                   Vulkan/AllocationCounter.cpp)
    target_link_libraries(hbao_d3d12_tests PRIVATE hbao_d3d12_test_device hbao_test_scenes
                          hbao_plugin GTest::gtest GTest::gtest_main hbao_warnings)
    target_compile_definitions(hbao_d3d12_tests PRIVATE
        HBAO_CONFIG_DIR="${PROJECT_SOURCE_DIR}/Config"
        HBAO_PLUGIN_DESCRIPTOR="${PROJECT_SOURCE_DIR}/plugin.json")
    target_compile_options(hbao_d3d12_tests PRIVATE -Wno-missing-field-initializers)
    # vkd3d's D3D12 objects are C structures behind COM vtables, with no C++ type information, so
    # UBSan's vptr check would flag every method call through the C++ declarations of d3d12.h.
    if(HBAO_SANITIZE)
        foreach(target hbao_d3d12_shader_tests hbao_d3d12_test_device hbao_d3d12_tests)
            target_compile_options(${target} PRIVATE -fno-sanitize=vptr)
        endforeach()
    endif()
    # The D3D12 benchmark (figures, not a test; one small run checks it works).
    add_executable(hbao_d3d12_benchmark Benchmarks/D3D12Benchmark.cpp)
    target_link_libraries(hbao_d3d12_benchmark PRIVATE hbao_d3d12_test_device hbao_test_scenes
                          CLI11::CLI11 hbao_warnings)
    target_compile_options(hbao_d3d12_benchmark PRIVATE -Wno-missing-field-initializers)
    if(HBAO_SANITIZE)
        target_compile_options(hbao_d3d12_benchmark PRIVATE -fno-sanitize=vptr)
    endif()
    add_test(NAME D3D12Benchmark.Runs
             COMMAND hbao_d3d12_benchmark --size 64x36 --frames 3 --warmup 1)
    set_tests_properties(D3D12Benchmark.Runs PROPERTIES TIMEOUT 300
                         ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")
    gtest_discover_tests(hbao_d3d12_tests DISCOVERY_TIMEOUT 60
                         PROPERTIES TIMEOUT 600 ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")
    gtest_discover_tests(hbao_d3d12_shader_tests DISCOVERY_TIMEOUT 60
                         PROPERTIES TIMEOUT 600 ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")
else()
    add_test(NAME D3D12Shaders.SkippedWithoutVkd3d
             COMMAND sh -c "echo 'skipped: the D3D12 shaders were not built or tested: HBAO_BUILD_D3D12 is off, its default where spirv-cross or libvkd3d-utils is not found (install spirv-cross, libvkd3d-dev and libvkd3d-utils1, or run ThirdParty/install-packages.sh)'; exit 77")
    set_tests_properties(D3D12Shaders.SkippedWithoutVkd3d PROPERTIES SKIP_RETURN_CODE 77)
endif()

# Every backend against the CPU reference (Tests/Conformance), and the numerical stress suite,
# through the backends under test.
add_subdirectory(Conformance)

# The Vulkan benchmark (figures, not a test) and its two baseline shaders.
set(HBAO_BENCH_SPIRV ${CMAKE_CURRENT_BINARY_DIR}/bench_spirv)
file(MAKE_DIRECTORY ${HBAO_BENCH_SPIRV})
foreach(shader ClassicHBAO CopyDepth)
    add_custom_command(
        OUTPUT ${HBAO_BENCH_SPIRV}/${shader}.h
        COMMAND ${HBAO_GLSLANG_VALIDATOR} -V --target-env vulkan1.1 -I${PROJECT_SOURCE_DIR}/Shaders
                --vn kSpirv_${shader} -o ${HBAO_BENCH_SPIRV}/${shader}.h
                ${CMAKE_CURRENT_SOURCE_DIR}/Benchmarks/${shader}.comp
        DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Benchmarks/${shader}.comp
                ${PROJECT_SOURCE_DIR}/Shaders/HBAOCommon.glsl ${PROJECT_SOURCE_DIR}/Shaders/HBAOShared.h
        VERBATIM)
endforeach()
# The baselines as a library: the accuracy tools run them on the mini-engine's depth buffers.
add_library(hbao_compute_baselines STATIC Benchmarks/ComputeBaseline.cpp
            ${HBAO_BENCH_SPIRV}/ClassicHBAO.h ${HBAO_BENCH_SPIRV}/CopyDepth.h)
target_include_directories(hbao_compute_baselines PUBLIC Benchmarks ${HBAO_BENCH_SPIRV})
target_link_libraries(hbao_compute_baselines PUBLIC Vulkan::Vulkan PRIVATE hbao_shader_interface hbao_warnings)
target_compile_options(hbao_compute_baselines PRIVATE -Wno-missing-field-initializers)
add_executable(hbao_vulkan_benchmark Benchmarks/VulkanBenchmark.cpp)
target_link_libraries(hbao_vulkan_benchmark PRIVATE hbao_vulkan hbao_core_internal hbao_vulkan_test_device
                      hbao_compute_baselines hbao_test_scenes CLI11::CLI11)
target_compile_options(hbao_vulkan_benchmark PRIVATE -Wno-missing-field-initializers)
# The pass profile (figures, not a test): each pass of the default frame beside its ablations and
# candidate redesigns, compiled from the library's shader sources with HBAO_PROFILE_* defines,
# and the floor study's copy variants. NAME|SOURCE|DEFINES... per variant.
set(HBAO_PROFILE_VARIANTS
    "LinearizeDepth|Shaders/LinearizeDepth.comp"
    "LinearizeDepth_transposed|Shaders/LinearizeDepth.comp|HBAO_PROFILE_TRANSPOSED_SLICES"
    "LinearizeDepth_no_coverage|Shaders/LinearizeDepth.comp|HBAO_PROFILE_NO_COVERAGE"
    "LinearizeDepth_coverage_no_reach|Shaders/LinearizeDepth.comp|HBAO_PROFILE_COVERAGE_NO_REACH"
    "LinearizeDepth_coverage_subgroup|Shaders/LinearizeDepth.comp|HBAO_PROFILE_COVERAGE_SUBGROUP"
    "LinearizeDepth_coverage_words|Shaders/LinearizeDepth.comp|HBAO_PROFILE_COVERAGE_WORDS"
    "LinearizeDepth_coverage_dont_flatten|Shaders/LinearizeDepth.comp|HBAO_PROFILE_COVERAGE_DONT_FLATTEN"
    "LinearizeDepth_coverage_no_global|Shaders/LinearizeDepth.comp|HBAO_PROFILE_COVERAGE_NO_GLOBAL"
    "CoarseAO|Shaders/CoarseAO.comp"
    "CoarseAO_constant_samples|Shaders/CoarseAO.comp|HBAO_PROFILE_CONSTANT_SAMPLES"
    "CoarseAO_constant_normal|Shaders/CoarseAO.comp|HBAO_PROFILE_CONSTANT_NORMAL"
    "CoarseAO_cheap_sample|Shaders/CoarseAO.comp|HBAO_PROFILE_CHEAP_SAMPLE"
    "CoarseAO_constant_cheap|Shaders/CoarseAO.comp|HBAO_PROFILE_CONSTANT_SAMPLES|HBAO_PROFILE_CHEAP_SAMPLE|HBAO_PROFILE_CONSTANT_NORMAL"
    "CoarseAO_shared_depth|Shaders/CoarseAO.comp|HBAO_PROFILE_SHARED_DEPTH"
    "CoarseAO_buffer_samples|Shaders/CoarseAO.comp|HBAO_PROFILE_BUFFER_SAMPLES"
    "CoarseAO_16x4|Shaders/CoarseAO.comp|HBAO_PROFILE_GROUP_X=16|HBAO_PROFILE_GROUP_Y=4"
    "CoarseAO_32x2|Shaders/CoarseAO.comp|HBAO_PROFILE_GROUP_X=32|HBAO_PROFILE_GROUP_Y=2"
    "CoarseAO_buffer_16x4|Shaders/CoarseAO.comp|HBAO_PROFILE_BUFFER_SAMPLES|HBAO_PROFILE_GROUP_X=16|HBAO_PROFILE_GROUP_Y=4"
    "CoarseAO_buffer_32x2|Shaders/CoarseAO.comp|HBAO_PROFILE_BUFFER_SAMPLES|HBAO_PROFILE_GROUP_X=32|HBAO_PROFILE_GROUP_Y=2"
    "CoarseAO_shared_buffer|Shaders/CoarseAO.comp|HBAO_PROFILE_SHARED_DEPTH|HBAO_PROFILE_BUFFER_SAMPLES"
    "LinearizeDepth_slice_normals|Shaders/LinearizeDepth.comp|HBAO_PROFILE_LINEARIZE_SLICE_NORMALS"
    "CoarseAO_write_slice_normals|Shaders/CoarseAO.comp|HBAO_PROFILE_WRITE_SLICE_NORMALS"
    "CoarseAO_slice_normals|Shaders/CoarseAO.comp|HBAO_PROFILE_SLICE_NORMALS"
    "CoarseAO_half_paired_terms|Shaders/CoarseAO.comp|HBAO_PROFILE_HALF_PAIRED_TERMS"
    "CoarseAO_double_fetch|Shaders/CoarseAO.comp|HBAO_PROFILE_DOUBLE_FETCH"
    "CoarseAO_double_fetch_twin|Shaders/CoarseAO.comp|HBAO_PROFILE_DOUBLE_FETCH|HBAO_PROFILE_DOUBLE_FETCH_TWIN"
    "CoarseAO_rolled_directions|Shaders/CoarseAO.comp|HBAO_PROFILE_ROLLED_DIRECTIONS"
    "CoarseAO_rolled_steps|Shaders/CoarseAO.comp|HBAO_PROFILE_ROLLED_DIRECTIONS|HBAO_PROFILE_ROLLED_STEPS"
    "BlurAO|Shaders/BlurAO.comp"
    "BlurAO_constant_depth|Shaders/BlurAO.comp|HBAO_PROFILE_CONSTANT_BLUR_DEPTH"
    "BlurAO_constant_ao|Shaders/BlurAO.comp|HBAO_PROFILE_CONSTANT_BLUR_AO"
    "BlurAO_fused|Shaders/BlurAO.comp|HBAO_PROFILE_FUSED_BLUR"
    "BlurAO_fused_constant_loads|Shaders/BlurAO.comp|HBAO_PROFILE_FUSED_BLUR|HBAO_PROFILE_CONSTANT_BLUR_DEPTH|HBAO_PROFILE_CONSTANT_BLUR_AO"
    "BlurAO_fused_cheap_weight|Shaders/BlurAO.comp|HBAO_PROFILE_FUSED_BLUR|HBAO_PROFILE_CHEAP_BLUR_WEIGHT"
    "BlurAO_fused_8x32|Shaders/BlurAO.comp|HBAO_PROFILE_FUSED_BLUR|HBAO_PROFILE_FUSED_GROUP_X=8|HBAO_PROFILE_FUSED_GROUP_Y=32"
    "BlurAO_fused_8x32_stride20|Shaders/BlurAO.comp|HBAO_PROFILE_FUSED_BLUR|HBAO_PROFILE_FUSED_GROUP_X=8|HBAO_PROFILE_FUSED_GROUP_Y=32|HBAO_PROFILE_FUSED_STRIDE=20"
    "BlurAO_fused_16x32|Shaders/BlurAO.comp|HBAO_PROFILE_FUSED_BLUR|HBAO_PROFILE_FUSED_GROUP_X=16|HBAO_PROFILE_FUSED_GROUP_Y=32"
    "BlurAO_fused_8x64|Shaders/BlurAO.comp|HBAO_PROFILE_FUSED_BLUR|HBAO_PROFILE_FUSED_GROUP_X=8|HBAO_PROFILE_FUSED_GROUP_Y=64"
    "BlurAO_store_only|Shaders/BlurAO.comp|HBAO_PROFILE_STORE_ONLY"
    "CopyDepth|Tests/Benchmarks/CopyDepth.comp"
    "CopyDepth_16x16|Tests/Benchmarks/CopyDepth.comp|HBAO_COPY_GROUP_X=16|HBAO_COPY_GROUP_Y=16"
    "CopyDepth_r32f|Tests/Benchmarks/CopyDepth.comp|HBAO_COPY_OUTPUT_FORMAT=r32f|HBAO_COPY_GROUP_X=16|HBAO_COPY_GROUP_Y=16"
    "CopyDepth_r16f|Tests/Benchmarks/CopyDepth.comp|HBAO_COPY_OUTPUT_FORMAT=r16f|HBAO_COPY_GROUP_X=16|HBAO_COPY_GROUP_Y=16"
    "CopyDepth_r8|Tests/Benchmarks/CopyDepth.comp|HBAO_COPY_OUTPUT_FORMAT=r8|HBAO_COPY_GROUP_X=16|HBAO_COPY_GROUP_Y=16"
    "CopyDepth_64x4|Tests/Benchmarks/CopyDepth.comp|HBAO_COPY_GROUP_X=64|HBAO_COPY_GROUP_Y=4"
    "CopyDepth_4pt|Tests/Benchmarks/CopyDepth.comp|HBAO_COPY_PIXELS_PER_THREAD=4|HBAO_COPY_GROUP_X=16|HBAO_COPY_GROUP_Y=16")
set(HBAO_PROFILE_SPIRV ${CMAKE_CURRENT_BINARY_DIR}/profile_spirv)
file(MAKE_DIRECTORY ${HBAO_PROFILE_SPIRV})
file(GLOB HBAO_PROFILE_INCLUDES ${PROJECT_SOURCE_DIR}/Shaders/*.glsl ${PROJECT_SOURCE_DIR}/Shaders/*.h)
set(HBAO_PROFILE_HEADERS)
set(HBAO_PROFILE_TABLE "// Generated by Tests/CMakeLists.txt.\n")
foreach(variant IN LISTS HBAO_PROFILE_VARIANTS)
    string(REPLACE "|" ";" fields "${variant}")
    list(POP_FRONT fields name source)
    list(TRANSFORM fields PREPEND "-D")
    add_custom_command(
        OUTPUT ${HBAO_PROFILE_SPIRV}/${name}.h
        COMMAND ${HBAO_GLSLANG_VALIDATOR} -V --target-env vulkan1.1 -I${PROJECT_SOURCE_DIR}/Shaders
                ${fields} --vn kSpirv_Profile_${name} -o ${HBAO_PROFILE_SPIRV}/${name}.h
                ${PROJECT_SOURCE_DIR}/${source}
        DEPENDS ${PROJECT_SOURCE_DIR}/${source} ${HBAO_PROFILE_INCLUDES}
        VERBATIM)
    list(APPEND HBAO_PROFILE_HEADERS ${HBAO_PROFILE_SPIRV}/${name}.h)
    string(APPEND HBAO_PROFILE_TABLE "#include \"${name}.h\"\n")
endforeach()
string(APPEND HBAO_PROFILE_TABLE
       "#define PROFILE_CODE(name) Code{kSpirv_Profile_##name, sizeof(kSpirv_Profile_##name)}\n")
file(WRITE ${HBAO_PROFILE_SPIRV}/ProfileShaders.inc.new "${HBAO_PROFILE_TABLE}")
configure_file(${HBAO_PROFILE_SPIRV}/ProfileShaders.inc.new ${HBAO_PROFILE_SPIRV}/ProfileShaders.inc
               COPYONLY)
add_executable(hbao_pass_profile Benchmarks/PassProfile.cpp ${HBAO_PROFILE_HEADERS})
target_include_directories(hbao_pass_profile PRIVATE ${HBAO_PROFILE_SPIRV})
target_link_libraries(hbao_pass_profile PRIVATE hbao_vulkan hbao_core_internal hbao_vulkan_test_device
                      hbao_test_scenes CLI11::CLI11 hbao_warnings)
target_compile_options(hbao_pass_profile PRIVATE -Wno-missing-field-initializers)
# Every candidate of the profile writes what the shipped pass writes, under the validation layer.
add_test(NAME PassProfile.CandidatesMatchTheShippedPasses
         COMMAND hbao_pass_profile --size 160x96 --frames 2 --warmup 0 --validation
                 --check-candidates --json ${CMAKE_CURRENT_BINARY_DIR}/pass_profile_check.json)
set_tests_properties(PassProfile.CandidatesMatchTheShippedPasses PROPERTIES TIMEOUT 300
                     ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")
# Sky fraction, optional features on/off and RenderAO's CPU time (figures, not a test).
add_executable(hbao_skip_benchmark Benchmarks/SkipBenchmark.cpp Vulkan/AllocationCounter.cpp)
target_include_directories(hbao_skip_benchmark PRIVATE Vulkan)
target_link_libraries(hbao_skip_benchmark PRIVATE hbao_vulkan hbao_vulkan_test_device
                      hbao_test_scenes CLI11::CLI11 hbao_warnings)
target_compile_options(hbao_skip_benchmark PRIVATE -Wno-missing-field-initializers)
add_subdirectory(Accuracy)

# The GL benchmark (figures, not a test): the Vulkan benchmark's configurations on both GL paths
# (compute and the forced fragment path) of the headless GL device, with the Vulkan benchmark's two
# baselines compiled as GL compute shaders. Their GLSL is embedded at configure time (a change
# to either file re-runs CMake); HBAOCommon.glsl comes from the GL backend's own embedded copy.
set(HBAO_GL_BENCH_GLSL ${CMAKE_CURRENT_BINARY_DIR}/gl_bench_glsl)
set(hbao_gl_bench_text "// Generated by Tests/CMakeLists.txt: the benchmark baselines' GLSL.\n")
foreach(shader ClassicHBAO CopyDepth)
    set(hbao_gl_bench_file ${CMAKE_CURRENT_SOURCE_DIR}/Benchmarks/${shader}.comp)
    file(READ ${hbao_gl_bench_file} hbao_gl_bench_body)
    string(APPEND hbao_gl_bench_text
           "constexpr const char kGlsl_${shader}[] = R\"hbaoglsl(${hbao_gl_bench_body})hbaoglsl\";\n")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${hbao_gl_bench_file})
endforeach()
file(WRITE ${HBAO_GL_BENCH_GLSL}/BaselineGLSL.h.new "${hbao_gl_bench_text}")
configure_file(${HBAO_GL_BENCH_GLSL}/BaselineGLSL.h.new ${HBAO_GL_BENCH_GLSL}/BaselineGLSL.h COPYONLY)
add_executable(hbao_gl_benchmark Benchmarks/GLBenchmark.cpp)
target_include_directories(hbao_gl_benchmark PRIVATE ${HBAO_GL_BENCH_GLSL})
target_link_libraries(hbao_gl_benchmark PRIVATE hbao_gl hbao_core_internal hbao_gl_test_device
                      hbao_test_scenes CLI11::CLI11 hbao_warnings)
# Smoke only: it builds and runs (both paths, every configuration, no KHR_debug message).
add_test(NAME GLBenchmark.Runs
         COMMAND hbao_gl_benchmark --size 64x36 --frames 3 --warmup 1
                 --json ${CMAKE_CURRENT_BINARY_DIR}/gl_benchmark_smoke.json)
set_tests_properties(GLBenchmark.Runs PROPERTIES TIMEOUT 300
                     ENVIRONMENT "${HBAO_VULKAN_TEST_ENV}")

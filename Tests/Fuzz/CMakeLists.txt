# libFuzzer targets for what reads an application's or a file's input without a GPU: the glTF
# loader, the ini files and console lines, plugin.json, projection analysis and parameter and
# frame validation. Built only by the fuzz preset (HBAO_FUZZ: clang, ASan + UBSan);
# run-fuzzers.sh fuzzes each for a fixed time. Here each target is one test, a pass over its seed
# corpus, Corpus/<name>/: a crash, a leak, a UBSan report, an input that runs past 10 s or a broken
# invariant fails it. The pass only reads the corpus; a failing input is written to
# findings/<name>/ in the build folder.
include(${PROJECT_SOURCE_DIR}/Tests/MiniEngine/GltfScene.cmake)

# clang links libFuzzer from its compiler-rt package, which Debian only recommends with clang (so a
# --no-install-recommends install lacks it): without this check the first target fails to link.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS -fsanitize=fuzzer)
set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=fuzzer)
check_cxx_source_compiles([[
#include <cstddef>
#include <cstdint>
extern "C" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }
]] HBAO_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
hbao_require_package(HBAO_HAVE_LIBFUZZER "libFuzzer (clang's compiler-rt)" "libclang-rt-14-dev")

add_custom_target(hbao_fuzz_targets)

function(hbao_fuzz_target name)
    set(target hbao_fuzz_${name})
    string(REGEX REPLACE "([a-z])([A-Z])" "\\1_\\2" target "${target}")
    string(TOLOWER "${target}" target)
    add_executable(${target} Fuzz${name}.cpp)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${target} PRIVATE ${ARGN} hbao_warnings)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    add_dependencies(hbao_fuzz_targets ${target})
    set(findings ${CMAKE_CURRENT_BINARY_DIR}/findings/${name})
    file(MAKE_DIRECTORY ${findings})
    add_test(NAME Fuzz.${name}.SeedCorpus
             COMMAND ${target} -runs=0 -timeout=10 -artifact_prefix=${findings}/
                     ${CMAKE_CURRENT_SOURCE_DIR}/Corpus/${name})
    set_tests_properties(Fuzz.${name}.SeedCorpus PROPERTIES TIMEOUT 120
                         ENVIRONMENT "UBSAN_OPTIONS=print_stacktrace=1")
endfunction()

hbao_fuzz_target(GltfLoader hbao_gltf_scene)
hbao_fuzz_target(Console hbao_plugin_settings)
hbao_fuzz_target(PluginDescriptor hbao_plugin_settings nlohmann_json::nlohmann_json)
hbao_fuzz_target(Projection hbao_core_internal)
hbao_fuzz_target(Parameters hbao_core_internal)

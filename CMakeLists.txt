cmake_minimum_required(VERSION 3.25)
project(HBAOPlus VERSION 0.1.0 DESCRIPTION "HBAO+ ambient occlusion for game engines" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HBAO_WARNINGS_AS_ERRORS "Build with -Werror" OFF)
option(HBAO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HBAO_SANITIZE_THREAD "Build the plugin's thread-safety tests with ThreadSanitizer" OFF)
option(HBAO_BUILD_TESTS "Build the tests and the mini-engine" ON)
option(HBAO_FUZZ "Build only the libFuzzer targets of Tests/Fuzz (clang), under ASan + UBSan" OFF)

add_library(hbao_warnings INTERFACE)
target_compile_options(hbao_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${HBAO_WARNINGS_AS_ERRORS}>:-Werror>)
if(HBAO_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                        -fno-sanitize-recover=all)
    add_link_options(-fsanitize=address,undefined)
endif()
if(HBAO_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "HBAO_FUZZ needs clang (libFuzzer): configure with the fuzz preset")
    endif()
    # Every library the fuzz targets link is instrumented for libFuzzer's coverage feedback;
    # only the targets themselves link libFuzzer's main (Tests/Fuzz).
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                        -fno-sanitize-recover=all)
    add_link_options(-fsanitize=address,undefined)
endif()
if(HBAO_SANITIZE_THREAD)
    add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
    add_link_options(-fsanitize=thread)
endif()

include(GNUInstallDirs)
include(ThirdParty/Dependencies.cmake)
enable_testing()

if(HBAO_FUZZ)
    # The fuzz build makes what its targets link and nothing else: the backends need a GPU and are
    # not fuzzed, and nothing of it is installed.
    add_subdirectory(Shaders EXCLUDE_FROM_ALL)
    add_subdirectory(Source EXCLUDE_FROM_ALL)
    add_subdirectory(Plugin EXCLUDE_FROM_ALL)
    add_subdirectory(Tests/Fuzz)
    return()
endif()
add_subdirectory(Shaders)
add_subdirectory(Source)
add_subdirectory(Plugin)
include(ThirdParty/Install.cmake)
if(HBAO_BUILD_TESTS AND WIN32)
    # The Windows build's own tests: Tests/ is the Linux suite (lavapipe, EGL, GoogleTest, ...).
    add_subdirectory(Tests/Windows)
elseif(HBAO_BUILD_TESTS)
    add_subdirectory(Tests)
endif()

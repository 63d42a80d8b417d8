# A minimal engine-side project that uses the installed plugin package, as an engine would.
cmake_minimum_required(VERSION 3.25)
project(HBAOPlusConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(HBAOPlus 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE HBAOPlus::hbao_plugin)
target_compile_definitions(consumer PRIVATE HBAO_DATA_DIR="${HBAOPlus_DATA_DIR}")

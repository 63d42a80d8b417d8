# A minimal engine-side project that uses the installed plugin package, as an engine would.
cmake_minimum_required(VERSION 3.25)
project(HBAOPlusConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(HBAOPlus 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE HBAOPlus::hbao_plugin)
target_compile_definitions(consumer PRIVATE HBAO_DATA_DIR="${HBAOPlus_DATA_DIR}")

# The plugin's own sources (-DHBAO_PLUGIN_SOURCE_DIR=<repository>/Plugin) built here against the
# installed headers and libraries alone: a plugin file that includes a header the package does not
# install fails to compile. The same program then runs on this build of the plugin.
if(HBAO_PLUGIN_SOURCE_DIR)
    file(GLOB plugin_sources CONFIGURE_DEPENDS ${HBAO_PLUGIN_SOURCE_DIR}/Source/*.cpp)
    if(NOT plugin_sources)
        message(FATAL_ERROR "no plugin sources in ${HBAO_PLUGIN_SOURCE_DIR}/Source")
    endif()
    add_library(plugin_from_sources STATIC ${plugin_sources})
    target_link_libraries(plugin_from_sources PUBLIC HBAOPlus::hbao_core HBAOPlus::hbao_vulkan
                          HBAOPlus::hbao_gl PRIVATE nlohmann_json::nlohmann_json)
    add_executable(consumer_on_plugin_sources main.cpp)
    target_link_libraries(consumer_on_plugin_sources PRIVATE plugin_from_sources)
    target_compile_definitions(consumer_on_plugin_sources PRIVATE
                               HBAO_DATA_DIR="${HBAOPlus_DATA_DIR}")
    add_executable(cvar_table_on_plugin_sources
                   ${HBAO_PLUGIN_SOURCE_DIR}/Tools/PrintConsoleVariableTable.cpp)
    target_link_libraries(cvar_table_on_plugin_sources PRIVATE plugin_from_sources)
endif()

# A minimal engine-side project that uses the installed plugin package, as an engine would.
cmake_minimum_required(VERSION 3.25)
project(HBAOPlusConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(HBAOPlus 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE HBAOPlus::hbao_plugin)
# A package built with D3D12 brings HBAOPlus::hbao_d3d12, which the plugin links.
set(consumer_d3d12 0)
if(HBAOPlus_D3D12)
    if(NOT TARGET HBAOPlus::hbao_d3d12)
        message(FATAL_ERROR "HBAOPlus_D3D12 is on but the package has no HBAOPlus::hbao_d3d12")
    endif()
    set(consumer_d3d12 1)
endif()
target_compile_definitions(consumer PRIVATE HBAO_DATA_DIR="${HBAOPlus_DATA_DIR}"
                           HBAO_CONSUMER_D3D12=${consumer_d3d12})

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
    # The consumer is a Linux build: no D3D11 backend.
    target_compile_definitions(plugin_from_sources PRIVATE HBAO_PLUGIN_VULKAN=1
                               HBAO_PLUGIN_D3D11=0 HBAO_PLUGIN_D3D12=${consumer_d3d12})
    if(consumer_d3d12)
        target_link_libraries(plugin_from_sources PUBLIC HBAOPlus::hbao_d3d12)
    endif()
    add_executable(consumer_on_plugin_sources main.cpp)
    target_link_libraries(consumer_on_plugin_sources PRIVATE plugin_from_sources)
    target_compile_definitions(consumer_on_plugin_sources PRIVATE
                               HBAO_DATA_DIR="${HBAOPlus_DATA_DIR}"
                               HBAO_CONSUMER_D3D12=${consumer_d3d12})
    add_executable(cvar_table_on_plugin_sources
                   ${HBAO_PLUGIN_SOURCE_DIR}/Tools/PrintConsoleVariableTable.cpp)
    target_link_libraries(cvar_table_on_plugin_sources PRIVATE plugin_from_sources)
endif()

# The optional OGRE component, where the package has it: found by name, linked, and its media
# where the package says.
if(HBAOPlus_OGRE)
    find_package(HBAOPlus CONFIG REQUIRED COMPONENTS Ogre)
    add_executable(consumer_ogre ogre_main.cpp)
    target_link_libraries(consumer_ogre PRIVATE HBAOPlus::hbao_ogre)
    target_compile_definitions(consumer_ogre PRIVATE
                               HBAO_OGRE_MEDIA_DIR="${HBAOPlus_OGRE_MEDIA_DIR}")
endif()

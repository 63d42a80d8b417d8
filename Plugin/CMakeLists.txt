# What reads the plugin's text (plugin.json, the ini files, console lines and the command line):
# it needs no backend, so the fuzz build makes a library of it alone (below).
set(HBAO_PLUGIN_SETTINGS_SOURCES Source/ConfigFile.cpp Source/ConsoleCommands.cpp
    Source/ConsoleRegistry.cpp Source/ConsoleVariables.cpp Source/PluginDescriptor.cpp
    Source/RegularFile.cpp)
# The engine-facing plugin: descriptor, module lifecycle and engine adapter, console variables and
# the ini files of Config/.
add_library(hbao_plugin STATIC ${HBAO_PLUGIN_SETTINGS_SOURCES} Source/HBAOPlugin.cpp
            Source/PluginResult.cpp Source/StartupStatus.cpp)
target_include_directories(hbao_plugin PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Public>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hbao_plugin PUBLIC hbao_core hbao_gl
                      PRIVATE nlohmann_json::nlohmann_json
                              $<BUILD_INTERFACE:hbao_warnings>)
# The backends the plugin renders with; an engine of another RHI is refused at start-up as
# BackendNotBuilt. Vulkan is off by default on Windows, where nothing of this build can link a
# Vulkan loader (Debian has no Windows one); an engine that turns it on links its own vulkan-1.
# D3D12 is in where its backend is built (HBAO_BUILD_D3D12), D3D11 where its is (Windows).
set(hbao_plugin_vulkan_default ON)
if(WIN32)
    set(hbao_plugin_vulkan_default OFF)
endif()
option(HBAO_PLUGIN_VULKAN "The plugin renders on Vulkan engines (links hbao_vulkan)"
       ${hbao_plugin_vulkan_default})
if(HBAO_PLUGIN_VULKAN)
    target_link_libraries(hbao_plugin PUBLIC hbao_vulkan)
endif()
set(hbao_plugin_d3d12 OFF)
if(TARGET hbao_d3d12)
    target_link_libraries(hbao_plugin PUBLIC hbao_d3d12)
    set(hbao_plugin_d3d12 ON)
endif()
set(hbao_plugin_d3d11 OFF)
if(TARGET hbao_d3d11)
    target_link_libraries(hbao_plugin PUBLIC hbao_d3d11)
    set(hbao_plugin_d3d11 ON)
endif()
target_compile_definitions(hbao_plugin PRIVATE HBAO_PLUGIN_VULKAN=$<BOOL:${HBAO_PLUGIN_VULKAN}>
                                               HBAO_PLUGIN_D3D11=$<BOOL:${hbao_plugin_d3d11}>
                                               HBAO_PLUGIN_D3D12=$<BOOL:${hbao_plugin_d3d12}>)

add_executable(hbao_cvar_table Tools/PrintConsoleVariableTable.cpp)
target_link_libraries(hbao_cvar_table PRIVATE hbao_plugin hbao_warnings)

if(HBAO_FUZZ)
    add_library(hbao_plugin_settings STATIC ${HBAO_PLUGIN_SETTINGS_SOURCES})
    target_include_directories(hbao_plugin_settings PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/Public)
    target_link_libraries(hbao_plugin_settings PUBLIC hbao_core
                          PRIVATE nlohmann_json::nlohmann_json hbao_warnings)
endif()

# Integrations with engines we did not write, each built where its engine is found.
if(NOT WIN32 AND NOT HBAO_FUZZ)
    add_subdirectory(Integrations/Ogre)
endif()

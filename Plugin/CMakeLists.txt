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
target_link_libraries(hbao_plugin PUBLIC hbao_core hbao_vulkan hbao_gl
                      PRIVATE nlohmann_json::nlohmann_json
                              $<BUILD_INTERFACE:hbao_warnings>)

add_executable(hbao_cvar_table Tools/PrintConsoleVariableTable.cpp)
target_link_libraries(hbao_cvar_table PRIVATE hbao_plugin hbao_warnings)

if(HBAO_FUZZ)
    add_library(hbao_plugin_settings STATIC ${HBAO_PLUGIN_SETTINGS_SOURCES})
    target_include_directories(hbao_plugin_settings PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/Public)
    target_link_libraries(hbao_plugin_settings PUBLIC hbao_core
                          PRIVATE nlohmann_json::nlohmann_json hbao_warnings)
endif()

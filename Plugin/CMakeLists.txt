# The engine-facing plugin: descriptor, module lifecycle and engine adapter, console variables and
# the ini files of Config/.
add_library(hbao_plugin STATIC Source/ConfigFile.cpp Source/ConsoleCommands.cpp
            Source/ConsoleRegistry.cpp Source/ConsoleVariables.cpp Source/HBAOPlugin.cpp
            Source/PluginDescriptor.cpp Source/PluginResult.cpp Source/RegularFile.cpp
            Source/StartupStatus.cpp)
target_include_directories(hbao_plugin PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Public>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hbao_plugin PUBLIC hbao_core hbao_vulkan hbao_gl
                      PRIVATE nlohmann_json::nlohmann_json
                              $<BUILD_INTERFACE:hbao_warnings>)

add_executable(hbao_cvar_table Tools/PrintConsoleVariableTable.cpp)
target_link_libraries(hbao_cvar_table PRIVATE hbao_plugin hbao_warnings)

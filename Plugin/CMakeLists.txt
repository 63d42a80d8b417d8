# The engine-facing plugin. This issue's part: the console variables every parameter is tuned
# with and the loader for the ini files in Config/.
add_library(hbao_plugin STATIC Source/ConfigFile.cpp Source/ConsoleCommands.cpp
            Source/ConsoleRegistry.cpp Source/ConsoleVariables.cpp Source/PluginDescriptor.cpp)
target_include_directories(hbao_plugin PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/Public)
target_link_libraries(hbao_plugin PUBLIC hbao_core
                      PRIVATE PkgConfig::INIH nlohmann_json::nlohmann_json hbao_warnings)

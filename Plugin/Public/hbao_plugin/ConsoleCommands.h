// One parser for every way a console variable is set: the interactive console, a config file
// line and a command-line override.
//
//   r.HBAO.Radius 2        sets (also "r.HBAO.Radius=2")
//   r.HBAO.Radius          prints value, accepted values, help and who set it
//   r.HBAO.Radius ?        prints the help
//   r.HBAO.List            prints every variable
//   r.HBAO.Reset           back to the defaults
//   r.HBAO.Quality High    applies a quality preset
#pragma once

#include <hbao_plugin/ConsoleRegistry.h>

#include <string>
#include <string_view>
#include <vector>

namespace hbao::plugin {

struct CommandResult {
    bool ok = true;
    std::string output;  // what a console prints: the answer, or why the command was refused
};

CommandResult ExecuteCommand(ConsoleRegistry& registry, std::string_view line, SetBy source);

// `-cvar r.HBAO.Radius=2` and `-cvar=r.HBAO.Radius=2`, as set by the command line; other
// arguments are the engine's. One result per override found. A variable without a value
// (`-cvar r.HBAO.Radius=`) is refused naming it, as an empty value in an ini file is.
std::vector<CommandResult> ApplyCommandLine(ConsoleRegistry& registry, int argc,
                                            const char* const* argv);

}  // namespace hbao::plugin

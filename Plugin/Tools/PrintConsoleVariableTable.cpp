// Prints the README's console-variable table from the declarations:
//   ./build/release/Plugin/hbao_cvar_table > table.md
// and paste it between the cvar-table markers of README.md (a test keeps the two equal).
#include <hbao_plugin/ConsoleVariables.h>

#include <cstdio>

int main() {
    std::fputs(hbao::plugin::ConsoleVariableTable().c_str(), stdout);
    return 0;
}

// The r.HBAO.* console variables: one declaration each, with its type, default, range and help.
// Every HBAO+ parameter has one; a value outside the range or of the wrong type is refused with a
// message that gives the range, and the old value is kept.
#pragma once

#include <hbao/ParameterRanges.h>
#include <hbao_plugin/ViewSettings.h>

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace hbao::plugin {

enum class ValueType { Bool, Int, Float, Choice };

struct Choice {
    const char* text;  // accepted case-insensitively
    double value;      // also accepted as a number
};

struct ConsoleVariable {
    const char* name;
    ValueType type;
    const char* help;
    double minimum;  // Int/Float: the range; Choice: unused
    double maximum;
    bool minimumExclusive;
    std::span<const Choice> choices;
    double (*get)(const ViewSettings&);
    void (*set)(ViewSettings&, double);
    // The field of Parameters it holds, whose range and default it takes; None for the plugin's
    // own switches.
    ParameterId parameter = ParameterId::None;
};

// Console names compare without regard to case ("r.hbao.radius" is r.HBAO.Radius).
bool EqualsIgnoringCase(std::string_view a, std::string_view b);

// Every console variable, in the order the documentation lists them.
std::span<const ConsoleVariable> ConsoleVariables();
const ConsoleVariable* FindConsoleVariable(std::string_view name);  // case-insensitive

struct SetResult {
    bool ok = true;
    std::string message;  // why a set was refused, naming the variable and the accepted values
};

// Parses `text` as the variable's type and stores it if it is in range; otherwise leaves the
// settings untouched.
SetResult SetConsoleVariable(ViewSettings& settings, std::string_view name, std::string_view text);

// Each variable accepts a value on its own, and a field that only a feature reads accepts, while
// stored, the default that the feature refuses when on (r.HBAO.DepthThreshold.MaxViewDepth holds
// 0, and must be > 0 once r.HBAO.DepthThreshold is on), so that the two can be set in either
// order. Whether they agree is checked where a change is complete: after each set at the console,
// at the end of a config file, a preset or the command line. The first disagreement, in the
// order of the parameter table, naming both variables and the bound; none when the settings are
// what ValidateParameters accepts.
struct CombinationProblem {
    const ConsoleVariable* feature = nullptr;  // the switch whose field disagrees; null: none
    std::string message;
};
std::optional<CombinationProblem> FindCombinationProblem(const ViewSettings& settings);

// The variable that holds the field, or null (a field no variable holds).
const ConsoleVariable* FindConsoleVariable(ParameterId parameter);

// What a variable accepts, as its refusals say it: "[0, 0.5]", "one of 4, 8", "0, 1, true, ...".
std::string AcceptedValues(const ConsoleVariable& variable);

// The README's table of every variable (markdown), generated from the declarations so that it
// cannot drift: `hbao_cvar_table` prints it, a test compares it with README.md.
std::string ConsoleVariableTable();

// The current value as a console would print it ("0.1", "true", "FP16").
std::string FormatValue(const ConsoleVariable& variable, const ViewSettings& settings);

}  // namespace hbao::plugin

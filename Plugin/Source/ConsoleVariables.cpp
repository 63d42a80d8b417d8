#include <hbao/HBAO.h>
#include <hbao/ParameterRanges.h>
#include <hbao_plugin/ConsoleVariables.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

namespace hbao::plugin {
namespace {

constexpr Choice kStepCounts[] = {{"4", 4}, {"8", 8}};
constexpr Choice kBlurRadii[] = {{"2", 2}, {"4", 4}};
constexpr Choice kDepthStorages[] = {{"FP16", 0}, {"FP32", 1}};
constexpr Choice kClampModes[] = {{"Edge", 0}, {"Border", 1}};
constexpr Choice kDebugViews[] = {
    {"AO", 0}, {"Normals", 1}, {"NormalX", 2}, {"NormalY", 3}, {"NormalZ", 4}};

template <ParameterId id>
double GetParameter(const ViewSettings& s) {
    return FindParameterRange(id)->get(s.parameters);
}
template <ParameterId id>
void SetParameter(ViewSettings& s, double v) {
    FindParameterRange(id)->set(s.parameters, v);
}

// A variable for a field of Parameters: its type, help and range are the core table's, so the
// console accepts what validation accepts; its default is Parameters{}'s, which the table holds.
template <ParameterId id>
ConsoleVariable ForParameter(const char* name, std::span<const Choice> choices = {}) {
    const ParameterRange& range = *FindParameterRange(id);
    const ValueType type = range.type == ParameterType::Bool   ? ValueType::Bool
                           : range.type == ParameterType::Enum ? ValueType::Choice
                                                               : ValueType::Float;
    return {name,
            type,
            range.help,
            range.low,
            range.high,
            IsLowOpenWhereStored(range),
            choices,
            &GetParameter<id>,
            &SetParameter<id>,
            id};
}

// Every variable, in the order the documentation lists them. Built on first use: the ranges come
// from the core's table, which another translation unit holds.
std::span<const ConsoleVariable> Variables() {
    using Id = ParameterId;
    static const ConsoleVariable variables[] = {
        {"r.HBAO.Enable",
         ValueType::Bool,
         "Render HBAO+ at all; off skips the whole stage.",
         0,
         1,
         false,
         {},
         [](const ViewSettings& s) { return s.enable ? 1.0 : 0.0; },
         [](ViewSettings& s, double v) { s.enable = v != 0.0; }},
        ForParameter<Id::Radius>("r.HBAO.Radius"),
        ForParameter<Id::Bias>("r.HBAO.Bias"),
        ForParameter<Id::SmallScaleAO>("r.HBAO.SmallScaleAO"),
        ForParameter<Id::LargeScaleAO>("r.HBAO.LargeScaleAO"),
        ForParameter<Id::PowerExponent>("r.HBAO.PowerExponent"),
        ForParameter<Id::StepCount>("r.HBAO.StepCount", kStepCounts),
        ForParameter<Id::DepthStorage>("r.HBAO.DepthStorage", kDepthStorages),
        ForParameter<Id::DepthClampMode>("r.HBAO.DepthClampMode", kClampModes),
        ForParameter<Id::BlurEnable>("r.HBAO.Blur"),
        ForParameter<Id::BlurRadius>("r.HBAO.BlurRadius", kBlurRadii),
        ForParameter<Id::BlurSharpness>("r.HBAO.BlurSharpness"),
        ForParameter<Id::BlurSharpnessProfileEnable>("r.HBAO.BlurSharpnessProfile"),
        ForParameter<Id::BlurSharpnessProfileForegroundScale>(
            "r.HBAO.BlurSharpnessProfile.ForegroundScale"),
        ForParameter<Id::BlurSharpnessProfileForegroundViewDepth>(
            "r.HBAO.BlurSharpnessProfile.ForegroundViewDepth"),
        ForParameter<Id::BlurSharpnessProfileBackgroundViewDepth>(
            "r.HBAO.BlurSharpnessProfile.BackgroundViewDepth"),
        ForParameter<Id::ForegroundAOEnable>("r.HBAO.ForegroundAO"),
        ForParameter<Id::ForegroundAOViewDepth>("r.HBAO.ForegroundAO.ViewDepth"),
        ForParameter<Id::BackgroundAOEnable>("r.HBAO.BackgroundAO"),
        ForParameter<Id::BackgroundAOViewDepth>("r.HBAO.BackgroundAO.ViewDepth"),
        ForParameter<Id::DepthThresholdEnable>("r.HBAO.DepthThreshold"),
        ForParameter<Id::DepthThresholdMaxViewDepth>("r.HBAO.DepthThreshold.MaxViewDepth"),
        ForParameter<Id::DepthThresholdSharpness>("r.HBAO.DepthThreshold.Sharpness"),
        ForParameter<Id::EnableDualLayerAO>("r.HBAO.DualLayer"),
        {"r.HBAO.DebugView", ValueType::Choice, "Show the AO or the view-space normals.", 0, 0,
         false, kDebugViews, [](const ViewSettings& s) { return static_cast<double>(s.debugView); },
         [](ViewSettings& s, double v) {
             s.debugView = static_cast<RenderMask>(static_cast<uint32_t>(v));
         }},
    };
    return variables;
}

bool ParseNumber(std::string_view text, double* value) {
    const std::string s(text);
    if (s.empty()) return false;
    char* end = nullptr;
    *value = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size() && std::isfinite(*value);
}

// The shortest text that reads back as exactly `v`: a value and a bound that differ print
// differently (0.50000006 is not shown as 0.5). A value the float fields hold exactly prints as
// that float, so 0.1f reads "0.1", not its double expansion.
std::string FormatNumber(double v) {
    char buffer[64];
    const bool fitsFloat = std::fabs(v) <= std::numeric_limits<float>::max();
    const float asFloat = fitsFloat ? static_cast<float>(v) : 0.0f;
    const std::to_chars_result r = fitsFloat && static_cast<double>(asFloat) == v
                                       ? std::to_chars(buffer, buffer + sizeof(buffer), asFloat)
                                       : std::to_chars(buffer, buffer + sizeof(buffer), v);
    return std::string(buffer, r.ptr);
}

}  // namespace

bool EqualsIgnoringCase(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) ==
                      std::tolower(static_cast<unsigned char>(y));
           });
}

std::string AcceptedValues(const ConsoleVariable& v) {
    switch (v.type) {
        case ValueType::Bool:
            return "0, 1, true, false, on or off";
        case ValueType::Choice: {
            std::string list;
            for (const Choice& c : v.choices)
                list += (list.empty() ? "" : ", ") + std::string(c.text);
            return "one of " + list;
        }
        default:
            return std::string(v.minimumExclusive ? "(" : "[") + FormatNumber(v.minimum) + ", " +
                   (v.maximum >= kUnboundedParameter ? std::string("inf)")
                                                     : FormatNumber(v.maximum) + "]");
    }
}

std::string ConsoleVariableTable() {
    std::string table =
        "| variable | type | default | accepts | what it does |\n|---|---|---|---|---|\n";
    const ViewSettings defaults;
    for (const ConsoleVariable& v : Variables()) {
        const char* type = v.type == ValueType::Bool    ? "bool"
                           : v.type == ValueType::Int   ? "int"
                           : v.type == ValueType::Float ? "float"
                                                        : "choice";
        table += "| `" + std::string(v.name) + "` | " + type + " | " + FormatValue(v, defaults) +
                 " | " + AcceptedValues(v) + " | " + v.help + " |\n";
    }
    table +=
        "| `r.HBAO.Quality` | choice | Custom | a preset of Config/HBAOQualityPresets.ini, or "
        "Custom | Applies a quality preset; Custom, what it reads while none is applied, applies "
        "none and keeps every value. |\n";
    return table;
}

std::span<const ConsoleVariable> ConsoleVariables() {
    return Variables();
}

const ConsoleVariable* FindConsoleVariable(std::string_view name) {
    for (const ConsoleVariable& v : Variables())
        if (EqualsIgnoringCase(v.name, name)) return &v;
    return nullptr;
}

const ConsoleVariable* FindConsoleVariable(ParameterId parameter) {
    if (parameter == ParameterId::None) return nullptr;
    for (const ConsoleVariable& v : Variables())
        if (v.parameter == parameter) return &v;
    return nullptr;
}

std::optional<CombinationProblem> FindCombinationProblem(const ViewSettings& settings) {
    const Parameters& p = settings.parameters;
    for (const ParameterRange& range : ParameterRanges()) {
        if (range.type != ParameterType::Float || !IsParameterInUse(p, range.id)) continue;
        // Each variable has checked its own range; what is left is the open low bound that the
        // stored default sits on and the bound another field sets.
        const ConsoleVariable* bounding = FindConsoleVariable(range.greaterThan);
        const double value = range.get(p);
        const double low = bounding != nullptr ? bounding->get(settings) : range.low;
        const bool open = range.lowOpen || bounding != nullptr;
        if (open ? value > low : value >= low) continue;
        const ConsoleVariable* field = FindConsoleVariable(range.id);
        const ConsoleVariable* feature = FindConsoleVariable(range.enabledBy);
        if (field == nullptr || feature == nullptr) break;  // reported as a whole below
        std::string bound = std::string(open ? "> " : ">= ") +
                            (bounding != nullptr ? std::string(bounding->name) + " (" +
                                                       FormatValue(*bounding, settings) + ")"
                                                 : FormatNumber(low));
        return CombinationProblem{feature, std::string(feature->name) + " is on, so " +
                                               field->name + " must be " + bound + "; it is " +
                                               FormatValue(*field, settings)};
    }
    const Result r = ValidateParameters(p);
    if (!r)
        return CombinationProblem{nullptr,
                                  std::string("the r.HBAO values are refused: ") + r.detail};
    return std::nullopt;
}

SetResult SetConsoleVariable(ViewSettings& settings, std::string_view name, std::string_view text) {
    const ConsoleVariable* v = FindConsoleVariable(name);
    if (v == nullptr) return {false, "unknown console variable '" + std::string(name) + "'"};
    const auto refuse = [&] {
        return SetResult{false, std::string(v->name) + ": '" + std::string(text) +
                                    "' is not accepted; expected " + AcceptedValues(*v) +
                                    "; kept " + FormatValue(*v, settings)};
    };
    double value = 0.0;
    switch (v->type) {
        case ValueType::Bool:
            if (EqualsIgnoringCase(text, "true") || EqualsIgnoringCase(text, "on") || text == "1") {
                value = 1.0;
            } else if (!(EqualsIgnoringCase(text, "false") || EqualsIgnoringCase(text, "off") ||
                         text == "0")) {
                return refuse();
            }
            break;
        case ValueType::Choice: {
            const Choice* match = nullptr;
            double number = 0.0;
            const bool numeric = ParseNumber(text, &number);
            for (const Choice& c : v->choices)
                if (EqualsIgnoringCase(text, c.text) || (numeric && number == c.value)) match = &c;
            if (match == nullptr) return refuse();
            value = match->value;
            break;
        }
        case ValueType::Int:
        case ValueType::Float: {
            if (!ParseNumber(text, &value)) return refuse();
            const bool low = v->minimumExclusive ? !(value > v->minimum) : !(value >= v->minimum);
            if (low || value > v->maximum) return refuse();
            if (v->type == ValueType::Int && value != std::floor(value)) return refuse();
            break;
        }
    }
    v->set(settings, value);
    return {};
}

std::string FormatValue(const ConsoleVariable& variable, const ViewSettings& settings) {
    const double value = variable.get(settings);
    switch (variable.type) {
        case ValueType::Bool:
            return value != 0.0 ? "true" : "false";
        case ValueType::Choice:
            for (const Choice& c : variable.choices)
                if (c.value == value) return c.text;
            return FormatNumber(value);
        default:
            return FormatNumber(value);
    }
}

}  // namespace hbao::plugin

#include <hbao_plugin/ConsoleVariables.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace hbao::plugin {
namespace {

constexpr double kUnbounded = 3.4e38;

constexpr Choice kStepCounts[] = {{"4", 4}, {"8", 8}};
constexpr Choice kBlurRadii[] = {{"2", 2}, {"4", 4}};
constexpr Choice kDepthStorages[] = {{"FP16", 0}, {"FP32", 1}};
constexpr Choice kClampModes[] = {{"Edge", 0}, {"Border", 1}};
constexpr Choice kDebugViews[] = {
    {"AO", 0}, {"Normals", 1}, {"NormalX", 2}, {"NormalY", 3}, {"NormalZ", 4}};

// The table is the single declaration of each variable; the macros only spell out the accessor
// lambdas, which differ by the field they touch.
#define HBAO_FIELD(field) [](const ViewSettings& s) { return static_cast<double>(s.field); }
#define HBAO_SET_FLOAT(field) [](ViewSettings& s, double v) { s.field = static_cast<float>(v); }
#define HBAO_SET_BOOL(field) [](ViewSettings& s, double v) { s.field = v != 0.0; }
#define HBAO_SET_ENUM(field, Type) \
    [](ViewSettings& s, double v) { s.field = static_cast<Type>(static_cast<uint32_t>(v)); }

const ConsoleVariable kVariables[] = {
    {"r.HBAO.Enable",
     ValueType::Bool,
     "Render HBAO+ at all; off skips the whole stage.",
     0,
     1,
     false,
     {},
     HBAO_FIELD(enable),
     HBAO_SET_BOOL(enable)},
    {"r.HBAO.Radius",
     ValueType::Float,
     "AO radius in metres.",
     0,
     kUnbounded,
     true,
     {},
     HBAO_FIELD(parameters.radius),
     HBAO_SET_FLOAT(parameters.radius)},
    {"r.HBAO.Bias",
     ValueType::Float,
     "Ignores samples at grazing angles; hides low-tessellation artefacts.",
     0,
     0.5,
     false,
     {},
     HBAO_FIELD(parameters.bias),
     HBAO_SET_FLOAT(parameters.bias)},
    {"r.HBAO.SmallScaleAO",
     ValueType::Float,
     "Weight of the nearest sample of each direction.",
     0,
     2,
     false,
     {},
     HBAO_FIELD(parameters.smallScaleAO),
     HBAO_SET_FLOAT(parameters.smallScaleAO)},
    {"r.HBAO.LargeScaleAO",
     ValueType::Float,
     "Weight of the other samples.",
     0,
     2,
     false,
     {},
     HBAO_FIELD(parameters.largeScaleAO),
     HBAO_SET_FLOAT(parameters.largeScaleAO)},
    {"r.HBAO.PowerExponent",
     ValueType::Float,
     "Final AO = pow(AO, PowerExponent).",
     1,
     4,
     false,
     {},
     HBAO_FIELD(parameters.powerExponent),
     HBAO_SET_FLOAT(parameters.powerExponent)},
    {"r.HBAO.StepCount", ValueType::Choice, "Steps per sampling direction.", 0, 0, false,
     kStepCounts, HBAO_FIELD(parameters.stepCount), HBAO_SET_ENUM(parameters.stepCount, StepCount)},
    {"r.HBAO.DepthStorage", ValueType::Choice, "Precision of the depths the AO pass samples.", 0, 0,
     false, kDepthStorages, HBAO_FIELD(parameters.depthStorage),
     HBAO_SET_ENUM(parameters.depthStorage, DepthStorage)},
    {"r.HBAO.DepthClampMode", ValueType::Choice,
     "Off-screen samples: Edge repeats the edge depth, Border occludes nothing.", 0, 0, false,
     kClampModes, HBAO_FIELD(parameters.depthClampMode),
     HBAO_SET_ENUM(parameters.depthClampMode, DepthClampMode)},
    {"r.HBAO.Blur",
     ValueType::Bool,
     "Depth-aware blur of the AO.",
     0,
     1,
     false,
     {},
     HBAO_FIELD(parameters.blur.enable),
     HBAO_SET_BOOL(parameters.blur.enable)},
    {"r.HBAO.BlurRadius", ValueType::Choice, "Blur taps on each side.", 0, 0, false, kBlurRadii,
     HBAO_FIELD(parameters.blur.radius), HBAO_SET_ENUM(parameters.blur.radius, BlurRadius)},
    {"r.HBAO.BlurSharpness",
     ValueType::Float,
     "How strongly the blur stops at depth edges; 0 blurs across them.",
     0,
     16,
     false,
     {},
     HBAO_FIELD(parameters.blur.sharpness),
     HBAO_SET_FLOAT(parameters.blur.sharpness)},
    {"r.HBAO.BlurSharpnessProfile",
     ValueType::Bool,
     "Vary the blur sharpness with depth.",
     0,
     1,
     false,
     {},
     HBAO_FIELD(parameters.blur.sharpnessProfile.enable),
     HBAO_SET_BOOL(parameters.blur.sharpnessProfile.enable)},
    {"r.HBAO.BlurSharpnessProfile.ForegroundScale",
     ValueType::Float,
     "Sharpness multiplier at the profile's foreground depth.",
     0,
     kUnbounded,
     false,
     {},
     HBAO_FIELD(parameters.blur.sharpnessProfile.foregroundSharpnessScale),
     HBAO_SET_FLOAT(parameters.blur.sharpnessProfile.foregroundSharpnessScale)},
    {"r.HBAO.BlurSharpnessProfile.ForegroundViewDepth",
     ValueType::Float,
     "View depth where the profile starts.",
     0,
     kUnbounded,
     false,
     {},
     HBAO_FIELD(parameters.blur.sharpnessProfile.foregroundViewDepth),
     HBAO_SET_FLOAT(parameters.blur.sharpnessProfile.foregroundViewDepth)},
    {"r.HBAO.BlurSharpnessProfile.BackgroundViewDepth",
     ValueType::Float,
     "View depth where the profile ends (greater than the foreground depth).",
     0,
     kUnbounded,
     true,
     {},
     HBAO_FIELD(parameters.blur.sharpnessProfile.backgroundViewDepth),
     HBAO_SET_FLOAT(parameters.blur.sharpnessProfile.backgroundViewDepth)},
    {"r.HBAO.ForegroundAO",
     ValueType::Bool,
     "Shrink the radius for close geometry.",
     0,
     1,
     false,
     {},
     HBAO_FIELD(parameters.foregroundAO.enable),
     HBAO_SET_BOOL(parameters.foregroundAO.enable)},
    {"r.HBAO.ForegroundAO.ViewDepth",
     ValueType::Float,
     "View depth nearer than which the radius shrinks (> 0 when enabled).",
     0,
     kUnbounded,
     false,
     {},
     HBAO_FIELD(parameters.foregroundAO.foregroundViewDepth),
     HBAO_SET_FLOAT(parameters.foregroundAO.foregroundViewDepth)},
    {"r.HBAO.BackgroundAO",
     ValueType::Bool,
     "Widen the radius for distant geometry.",
     0,
     1,
     false,
     {},
     HBAO_FIELD(parameters.backgroundAO.enable),
     HBAO_SET_BOOL(parameters.backgroundAO.enable)},
    {"r.HBAO.BackgroundAO.ViewDepth",
     ValueType::Float,
     "View depth beyond which the radius widens (> 0 when enabled).",
     0,
     kUnbounded,
     false,
     {},
     HBAO_FIELD(parameters.backgroundAO.backgroundViewDepth),
     HBAO_SET_FLOAT(parameters.backgroundAO.backgroundViewDepth)},
    {"r.HBAO.DepthThreshold",
     ValueType::Bool,
     "Fade AO out beyond a view depth.",
     0,
     1,
     false,
     {},
     HBAO_FIELD(parameters.depthThreshold.enable),
     HBAO_SET_BOOL(parameters.depthThreshold.enable)},
    {"r.HBAO.DepthThreshold.MaxViewDepth",
     ValueType::Float,
     "View depth where AO has faded out (> 0 when enabled).",
     0,
     kUnbounded,
     false,
     {},
     HBAO_FIELD(parameters.depthThreshold.maxViewDepth),
     HBAO_SET_FLOAT(parameters.depthThreshold.maxViewDepth)},
    {"r.HBAO.DepthThreshold.Sharpness",
     ValueType::Float,
     "How quickly AO fades near it.",
     0,
     kUnbounded,
     false,
     {},
     HBAO_FIELD(parameters.depthThreshold.sharpness),
     HBAO_SET_FLOAT(parameters.depthThreshold.sharpness)},
    {"r.HBAO.DualLayer",
     ValueType::Bool,
     "Use the second depth layer to remove halos behind foreground objects.",
     0,
     1,
     false,
     {},
     HBAO_FIELD(parameters.enableDualLayerAO),
     HBAO_SET_BOOL(parameters.enableDualLayerAO)},
    {"r.HBAO.DebugView", ValueType::Choice, "Show the AO or the view-space normals.", 0, 0, false,
     kDebugViews, HBAO_FIELD(debugView), HBAO_SET_ENUM(debugView, RenderMask)},
};

#undef HBAO_FIELD
#undef HBAO_SET_FLOAT
#undef HBAO_SET_BOOL
#undef HBAO_SET_ENUM

bool ParseNumber(std::string_view text, double* value) {
    const std::string s(text);
    if (s.empty()) return false;
    char* end = nullptr;
    *value = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size() && std::isfinite(*value);
}

std::string FormatNumber(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%g", v);
    return buffer;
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
                   (v.maximum >= kUnbounded ? std::string("inf)") : FormatNumber(v.maximum) + "]");
    }
}

std::string ConsoleVariableTable() {
    std::string table =
        "| variable | type | default | accepts | what it does |\n|---|---|---|---|---|\n";
    const ViewSettings defaults;
    for (const ConsoleVariable& v : kVariables) {
        const char* type = v.type == ValueType::Bool    ? "bool"
                           : v.type == ValueType::Int   ? "int"
                           : v.type == ValueType::Float ? "float"
                                                        : "choice";
        table += "| `" + std::string(v.name) + "` | " + type + " | " + FormatValue(v, defaults) +
                 " | " + AcceptedValues(v) + " | " + v.help + " |\n";
    }
    table +=
        "| `r.HBAO.Quality` | choice | Custom | a preset of Config/HBAOQualityPresets.ini | "
        "Applies a quality preset. |\n";
    return table;
}

std::span<const ConsoleVariable> ConsoleVariables() {
    return kVariables;
}

const ConsoleVariable* FindConsoleVariable(std::string_view name) {
    for (const ConsoleVariable& v : kVariables)
        if (EqualsIgnoringCase(v.name, name)) return &v;
    return nullptr;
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

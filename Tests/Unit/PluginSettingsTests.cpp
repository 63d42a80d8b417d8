// The r.HBAO.* console variables and the ini files of Config/.
#include <gtest/gtest.h>
#include <hbao/HBAO.h>
#include <hbao/ParameterRanges.h>
#include <hbao_plugin/ConfigFile.h>
#include <hbao_plugin/ConsoleRegistry.h>
#include <hbao_plugin/ConsoleVariables.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "TestFifo.h"

namespace hbao::plugin {
namespace {

const std::string kConfigDir = HBAO_CONFIG_DIR;

TEST(ConsoleVariables, EveryParameterHasOne) {
    ViewSettings s;
    const std::pair<const char*, const char*> sets[] = {
        {"r.HBAO.Enable", "off"},
        {"r.HBAO.Radius", "2.5"},
        {"r.HBAO.Bias", "0.3"},
        {"r.HBAO.SmallScaleAO", "1.5"},
        {"r.HBAO.LargeScaleAO", "0.5"},
        {"r.HBAO.PowerExponent", "3"},
        {"r.HBAO.StepCount", "8"},
        {"r.HBAO.DepthStorage", "fp32"},
        {"r.HBAO.DepthClampMode", "Border"},
        {"r.HBAO.Blur", "false"},
        {"r.HBAO.BlurRadius", "2"},
        {"r.HBAO.BlurSharpness", "8"},
        {"r.HBAO.BlurSharpnessProfile", "1"},
        {"r.HBAO.BlurSharpnessProfile.ForegroundScale", "2"},
        {"r.HBAO.BlurSharpnessProfile.ForegroundViewDepth", "3"},
        {"r.HBAO.BlurSharpnessProfile.BackgroundViewDepth", "30"},
        {"r.HBAO.ForegroundAO", "on"},
        {"r.HBAO.ForegroundAO.ViewDepth", "2"},
        {"r.HBAO.BackgroundAO", "true"},
        {"r.HBAO.BackgroundAO.ViewDepth", "50"},
        {"r.HBAO.DepthThreshold", "1"},
        {"r.HBAO.DepthThreshold.MaxViewDepth", "80"},
        {"r.HBAO.DepthThreshold.Sharpness", "20"},
        {"r.HBAO.DualLayer", "1"},
        {"r.HBAO.DebugView", "NormalY"},
    };
    std::set<std::string> covered;
    for (const auto& [name, value] : sets) {
        const SetResult r = SetConsoleVariable(s, name, value);
        EXPECT_TRUE(r.ok) << name << ": " << r.message;
        covered.insert(name);
    }
    for (const ConsoleVariable& v : ConsoleVariables())
        EXPECT_TRUE(covered.count(v.name)) << v.name;
    EXPECT_EQ(covered.size(), ConsoleVariables().size());

    const Parameters& p = s.parameters;
    EXPECT_FALSE(s.enable);
    EXPECT_EQ(s.debugView, RenderMask::DebugNormalY);
    EXPECT_EQ(p.radius, 2.5f);
    EXPECT_EQ(p.bias, 0.3f);
    EXPECT_EQ(p.smallScaleAO, 1.5f);
    EXPECT_EQ(p.largeScaleAO, 0.5f);
    EXPECT_EQ(p.powerExponent, 3.0f);
    EXPECT_EQ(p.stepCount, StepCount::Eight);
    EXPECT_EQ(p.depthStorage, DepthStorage::FP32);
    EXPECT_EQ(p.depthClampMode, DepthClampMode::ClampToBorder);
    EXPECT_FALSE(p.blur.enable);
    EXPECT_EQ(p.blur.radius, BlurRadius::Two);
    EXPECT_EQ(p.blur.sharpness, 8.0f);
    EXPECT_TRUE(p.blur.sharpnessProfile.enable);
    EXPECT_EQ(p.blur.sharpnessProfile.foregroundSharpnessScale, 2.0f);
    EXPECT_EQ(p.blur.sharpnessProfile.foregroundViewDepth, 3.0f);
    EXPECT_EQ(p.blur.sharpnessProfile.backgroundViewDepth, 30.0f);
    EXPECT_TRUE(p.foregroundAO.enable);
    EXPECT_EQ(p.foregroundAO.foregroundViewDepth, 2.0f);
    EXPECT_TRUE(p.backgroundAO.enable);
    EXPECT_EQ(p.backgroundAO.backgroundViewDepth, 50.0f);
    EXPECT_TRUE(p.depthThreshold.enable);
    EXPECT_EQ(p.depthThreshold.maxViewDepth, 80.0f);
    EXPECT_EQ(p.depthThreshold.sharpness, 20.0f);
    EXPECT_TRUE(p.enableDualLayerAO);
    EXPECT_TRUE(ValidateParameters(p).Ok());
}

TEST(ConsoleVariables, RefusedValuesSayTheRangeAndKeepTheOldValue) {
    ViewSettings s;
    SetResult r = SetConsoleVariable(s, "r.HBAO.Bias", "0.7");
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(s.parameters.bias, 0.1f);
    EXPECT_NE(r.message.find("[0, 0.5]"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("kept 0.1"), std::string::npos) << r.message;

    r = SetConsoleVariable(s, "r.HBAO.Radius", "0");
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.message.find("(0, inf)"), std::string::npos) << r.message;
    EXPECT_FALSE(SetConsoleVariable(s, "r.HBAO.Radius", "nan").ok);
    EXPECT_FALSE(SetConsoleVariable(s, "r.HBAO.Radius", "2m").ok);
    EXPECT_FALSE(SetConsoleVariable(s, "r.HBAO.Radius", "").ok);
    EXPECT_EQ(s.parameters.radius, 1.0f);

    r = SetConsoleVariable(s, "r.HBAO.StepCount", "6");
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.message.find("one of 4, 8"), std::string::npos) << r.message;
    EXPECT_FALSE(SetConsoleVariable(s, "r.HBAO.Blur", "yes").ok);
    EXPECT_TRUE(s.parameters.blur.enable);

    r = SetConsoleVariable(s, "r.HBAO.NoSuchThing", "1");
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.message.find("unknown console variable 'r.HBAO.NoSuchThing'"), std::string::npos);
}

TEST(ConsoleVariables, NamesAreCaseInsensitiveAndValuesPrintBack) {
    ViewSettings s;
    ASSERT_TRUE(SetConsoleVariable(s, "R.hbao.depthstorage", "FP32").ok);
    const ConsoleVariable* v = FindConsoleVariable("r.HBAO.DepthStorage");
    ASSERT_NE(v, nullptr);
    EXPECT_EQ(FormatValue(*v, s), "FP32");
    EXPECT_EQ(FormatValue(*FindConsoleVariable("r.HBAO.Blur"), s), "true");
    EXPECT_EQ(FormatValue(*FindConsoleVariable("r.HBAO.Bias"), s), "0.1");
    for (const ConsoleVariable& each : ConsoleVariables()) {
        EXPECT_GT(std::string(each.help).size(), 10u) << each.name;
        // What FormatValue prints is accepted back unchanged.
        ViewSettings copy;
        ASSERT_TRUE(SetConsoleVariable(copy, each.name, FormatValue(each, ViewSettings{})).ok)
            << each.name;
    }
}

// Each field of Parameters has one variable, which takes the core table's range, default and help
// and writes that field: the console refuses what validation would, and nothing else.
TEST(ConsoleVariables, EachParameterFieldHasOneWithTheTablesRange) {
    std::vector<int> variablesPerField(kParameterCount, 0);
    for (const ConsoleVariable& v : ConsoleVariables()) {
        const ParameterRange* field = FindParameterRange(v.parameter);
        if (field == nullptr) continue;
        SCOPED_TRACE(v.name);
        ++variablesPerField[static_cast<uint32_t>(field->id)];
        EXPECT_STREQ(v.help, field->help);
        EXPECT_EQ(v.get(ViewSettings{}), field->defaultValue);
        EXPECT_EQ(v.minimum, field->low);
        EXPECT_EQ(v.maximum, field->high);
        EXPECT_EQ(v.minimumExclusive, IsLowOpenWhereStored(*field));
        switch (field->type) {
            case ParameterType::Bool:
                EXPECT_EQ(v.type, ValueType::Bool);
                break;
            case ParameterType::Enum: {
                EXPECT_EQ(v.type, ValueType::Choice);
                std::vector<double> choices, values;
                for (const Choice& c : v.choices)
                    choices.push_back(c.value);
                for (uint32_t value : field->values)
                    values.push_back(value);
                EXPECT_EQ(choices, values);
                break;
            }
            case ParameterType::Float: {
                EXPECT_EQ(v.type, ValueType::Float);
                const auto accepts = [&](float value) {
                    ViewSettings s;
                    char text[32];
                    std::snprintf(text, sizeof(text), "%.9g", value);
                    return SetConsoleVariable(s, v.name, text).ok;
                };
                const auto low = static_cast<float>(field->low);
                EXPECT_EQ(accepts(low), !IsLowOpenWhereStored(*field));
                EXPECT_FALSE(accepts(std::nextafter(low, -1e30f)));
                EXPECT_TRUE(accepts(std::nextafter(low, 1e30f)));
                if (field->high < kUnboundedParameter) {
                    const auto high = static_cast<float>(field->high);
                    EXPECT_TRUE(accepts(high));
                    EXPECT_FALSE(accepts(std::nextafter(high, 1e30f)));
                }
                break;
            }
        }
        // The variable writes its own field and no other.
        ViewSettings s;
        // In float, as the field holds it.
        double other = field->type == ParameterType::Bool
                           ? 1.0 - field->defaultValue
                           : static_cast<double>(static_cast<float>(field->defaultValue) + 0.5f);
        for (uint32_t value : field->values)
            if (value != field->defaultValue) other = value;
        ASSERT_NE(other, field->defaultValue);
        v.set(s, other);
        for (const ParameterRange& each : ParameterRanges()) {
            EXPECT_EQ(each.get(s.parameters), each.id == field->id ? other : each.defaultValue)
                << each.path;
        }
    }
    for (const ParameterRange& field : ParameterRanges())
        EXPECT_EQ(variablesPerField[static_cast<uint32_t>(field.id)], 1) << field.path;
}

// The shipped defaults are exactly the library's defaults, as the core's parameter table holds
// them.
TEST(ConfigFile, DefaultIniHoldsTheLibraryDefaults) {
    ConsoleRegistry registry;
    const LoadReport r =
        LoadConfigFile(registry, kConfigDir + "/DefaultHBAO.ini", "SystemSettings");
    ASSERT_TRUE(r.Ok()) << (r.problems.empty() ? "" : r.problems.front());
    EXPECT_EQ(r.applied, static_cast<int>(ConsoleVariables().size()));
    const ViewSettings loaded = registry.Snapshot();
    const ViewSettings defaults;
    std::ifstream in(kConfigDir + "/DefaultHBAO.ini");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const ConsoleVariable& v : ConsoleVariables()) {
        const ParameterRange* field = FindParameterRange(v.parameter);
        EXPECT_EQ(v.get(loaded), field != nullptr ? field->defaultValue : v.get(defaults))
            << v.name;
        EXPECT_EQ(registry.WhoSet(v.name), SetBy::ConfigFile) << v.name;
        // The file documents every variable, so it is the place to look one up.
        EXPECT_NE(text.find(std::string("\n") + v.name + " = "), std::string::npos) << v.name;
    }
}

TEST(ConfigFile, QualityPresetsLoadAndValidate) {
    ConsoleRegistry registry;
    const LoadReport r = LoadQualityPresets(registry, kConfigDir + "/HBAOQualityPresets.ini");
    ASSERT_TRUE(r.Ok()) << (r.problems.empty() ? "" : r.problems.front());
    EXPECT_EQ(registry.PresetNames(),
              (std::vector<std::string>{"High", "Low", "Medium", "OriginalDefaults", "Ultra"}));
    int steps8 = 0;
    for (const std::string& preset : registry.PresetNames()) {
        ASSERT_TRUE(registry.Set("r.HBAO.Quality", preset, SetBy::Console).ok) << preset;
        const ViewSettings s = registry.Snapshot();
        EXPECT_TRUE(ValidateParameters(s.parameters).Ok()) << preset;
        steps8 += s.parameters.stepCount == StepCount::Eight;
    }
    EXPECT_EQ(steps8, 2);
}

// The calibrated presets hold the values the calibration fitted (Tests/Accuracy/Calibrate.cpp,
// its committed run), and the fit met its brightness target there: measured through the plugin,
// every calibrated preset's mean AO over the training views is within 0.005 of High's.
TEST(ConfigFile, QualityPresetsHoldTheCalibratedLook) {
    std::ifstream in(HBAO_CALIBRATION_JSON);
    ASSERT_TRUE(in.good()) << HBAO_CALIBRATION_JSON;
    const nlohmann::json calibration = nlohmann::json::parse(in);
    ASSERT_FALSE(calibration.at("quick").get<bool>()) << "a quick run is not a calibration";
    ConsoleRegistry registry;
    ASSERT_TRUE(LoadQualityPresets(registry, kConfigDir + "/HBAOQualityPresets.ini").Ok());
    int checked = 0;
    for (const nlohmann::json& preset : calibration.at("presets")) {
        const std::string name = preset.at("name");
        ASSERT_TRUE(registry.Set("r.HBAO.Quality", name, SetBy::Console).ok) << name;
        const Parameters p = registry.Snapshot().parameters;
        EXPECT_EQ(p.stepCount == StepCount::Eight ? 8 : 4, preset.at("step_count").get<int>())
            << name;
        EXPECT_EQ(p.blur.radius == BlurRadius::Two ? 2 : 4, preset.at("blur_radius").get<int>())
            << name;
        // The JSON prints 2 and 3 decimals, the ini the same digits.
        EXPECT_NEAR(p.bias, preset.at("bias").get<double>(), 5e-4) << name;
        EXPECT_NEAR(p.smallScaleAO, preset.at("small_scale_ao").get<double>(), 5e-4) << name;
        EXPECT_NEAR(p.largeScaleAO, preset.at("large_scale_ao").get<double>(), 5e-4) << name;
        EXPECT_NEAR(p.powerExponent, preset.at("power_exponent").get<double>(), 5e-4) << name;
        ++checked;
    }
    EXPECT_EQ(checked, 4);
    std::map<std::string, std::pair<double, int>> means;
    for (const nlohmann::json& row : calibration.at("rows")) {
        if (row.at("set") != "training" || row.at("look") != "calibrated") continue;
        auto& [sum, count] = means[row.at("preset").get<std::string>()];
        sum += row.at("mean_ao").get<double>();
        ++count;
    }
    ASSERT_EQ(means.size(), 4u);
    const double high = means["High"].first / means["High"].second;
    for (const auto& [name, mean] : means)
        EXPECT_NEAR(mean.first / mean.second, high, 0.005) << name;
}

// The original's defaults stay one preset away: cost and look as DefaultHBAO.ini has them.
TEST(ConfigFile, OriginalDefaultsPresetIsTheDefaults) {
    ConsoleRegistry registry;
    ASSERT_TRUE(LoadQualityPresets(registry, kConfigDir + "/HBAOQualityPresets.ini").Ok());
    ASSERT_TRUE(registry.Set("r.HBAO.Quality", "High", SetBy::Console).ok);
    ASSERT_TRUE(registry.Set("r.HBAO.Quality", "OriginalDefaults", SetBy::Console).ok);
    const Parameters preset = registry.Snapshot().parameters;
    ConsoleRegistry defaults;
    ASSERT_TRUE(LoadConfigFile(defaults, kConfigDir + "/DefaultHBAO.ini", "SystemSettings").Ok());
    const Parameters d = defaults.Snapshot().parameters;
    EXPECT_EQ(preset.stepCount, d.stepCount);
    EXPECT_EQ(preset.blur.enable, d.blur.enable);
    EXPECT_EQ(preset.blur.radius, d.blur.radius);
    EXPECT_EQ(preset.depthStorage, d.depthStorage);
    EXPECT_EQ(preset.bias, d.bias);
    EXPECT_EQ(preset.smallScaleAO, d.smallScaleAO);
    EXPECT_EQ(preset.largeScaleAO, d.largeScaleAO);
    EXPECT_EQ(preset.powerExponent, d.powerExponent);
}

TEST(ConfigFile, EveryBadLineIsReportedWithItsLineAndSkipped) {
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() / "hbao_bad_config_test.ini";
    {
        std::ofstream out(path, std::ios::binary);
        out << "[SystemSettings]\n"              // 1
               "r.Other.Thing = 5\n"             // 2: another system's, skipped quietly
               "r.HBAO.Radius = 2\n"             // 3
               "r.HBAO.Bias = 0.9\n"             // 4: out of range
               "this line has no equals sign\n"  // 5
               "[Unterminated\n"                 // 6
               "\x01\x02\x03 garbage\n"          // 7
               "r.HBAO.Radios = 2\n"             // 8: misspelt
               "[SystemSettings]\n"              // 9
               "r.HBAO.StepCount = 8\n";         // 10: still applies
    }
    ConsoleRegistry registry;
    const LoadReport r = LoadConfigFile(registry, path.string(), "SystemSettings");
    EXPECT_TRUE(r.opened);
    ASSERT_EQ(r.problems.size(), 5u);
    const std::string p = path.string();
    EXPECT_NE(r.problems[0].find(p + ":4: r.HBAO.Bias"), std::string::npos) << r.problems[0];
    EXPECT_NE(r.problems[1].find(p + ":5: missing '='"), std::string::npos) << r.problems[1];
    EXPECT_NE(r.problems[2].find(p + ":6: unterminated section"), std::string::npos)
        << r.problems[2];
    EXPECT_NE(r.problems[3].find(p + ":7: binary data"), std::string::npos) << r.problems[3];
    EXPECT_NE(r.problems[4].find(p + ":8: unknown console variable 'r.HBAO.Radios'"),
              std::string::npos)
        << r.problems[4];
    EXPECT_EQ(r.applied, 2);
    const ViewSettings s = registry.Snapshot();
    EXPECT_EQ(s.parameters.radius, 2.0f);
    EXPECT_EQ(s.parameters.bias, 0.1f) << "the refused value kept the old one";
    EXPECT_EQ(s.parameters.stepCount, StepCount::Eight) << "lines after bad ones still apply";

    const LoadReport missing = LoadConfigFile(registry, "/nonexistent/HBAO.ini", "SystemSettings");
    EXPECT_FALSE(missing.opened);
    ASSERT_EQ(missing.problems.size(), 1u);
    EXPECT_NE(missing.problems[0].find("/nonexistent/HBAO.ini: cannot be opened"),
              std::string::npos);
    std::filesystem::remove(path);
}

std::filesystem::path WriteTempFile(const char* name, const std::string& text) {
    const std::filesystem::path path = std::filesystem::temp_directory_path() / name;
    std::ofstream out(path, std::ios::binary);
    out << text;
    return path;
}

// Text already read loads as the same file does, its problems naming the source it is given.
TEST(ConfigFile, TextLoadsAsTheFileDoes) {
    const std::string text = "[SystemSettings]\nr.HBAO.Radius = 2\nr.HBAO.Bias = 0.9\n";
    const std::filesystem::path path = WriteTempFile("hbao_text_config_test.ini", text);
    ConsoleRegistry fromFile, fromText;
    const LoadReport file = LoadConfigFile(fromFile, path.string(), "SystemSettings");
    std::filesystem::remove(path);
    const LoadReport loaded = LoadConfigText(fromText, text, "engine.ini", "SystemSettings");
    EXPECT_TRUE(loaded.opened);
    EXPECT_EQ(loaded.applied, 1);
    EXPECT_EQ(loaded.applied, file.applied);
    ASSERT_EQ(loaded.problems.size(), 1u);
    ASSERT_EQ(file.problems.size(), 1u);
    EXPECT_EQ(loaded.problems[0].rfind("engine.ini:3: r.HBAO.Bias", 0), 0u) << loaded.problems[0];
    EXPECT_EQ(loaded.problems[0].substr(std::string("engine.ini").size()),
              file.problems[0].substr(path.string().size()));
    EXPECT_EQ(fromText.Snapshot().parameters.radius, 2.0f);
    EXPECT_EQ(fromText.WhoSet("r.HBAO.Radius"), SetBy::ConfigFile);

    std::ifstream in(kConfigDir + "/HBAOQualityPresets.ini");
    const std::string presets((std::istreambuf_iterator<char>(in)),
                              std::istreambuf_iterator<char>());
    ConsoleRegistry registry;
    const LoadReport r = LoadQualityPresetsText(registry, presets, "HBAOQualityPresets.ini");
    ASSERT_TRUE(r.Ok()) << (r.problems.empty() ? "" : r.problems.front());
    EXPECT_EQ(registry.PresetNames(),
              (std::vector<std::string>{"High", "Low", "Medium", "OriginalDefaults", "Ultra"}));
}

// A file's names follow the console's rule, case-insensitive; an r.HBAO. key where it does not
// apply is reported, as an unknown one is, instead of being dropped without a word.
TEST(ConfigFile, NamesAreCaseInsensitiveAndMisplacedKeysAreReported) {
    const std::filesystem::path path = WriteTempFile("hbao_case_config_test.ini",
                                                     "r.HBAO.Blur = 0\n"         // 1: no section
                                                     "[systemsettings]\n"        // 2
                                                     "R.hbao.radius = 3\n"       // 3
                                                     "[OtherSettings]\n"         // 4
                                                     "r.HBAO.Bias = 0.2\n"       // 5: misplaced
                                                     "r.Other.Thing = 1\n"       // 6: not ours
                                                     "[SystemSettings]\n"        // 7
                                                     "r.hbao.StepCount = 8\n");  // 8
    ConsoleRegistry registry;
    const LoadReport r = LoadConfigFile(registry, path.string(), "SystemSettings");
    const std::string p = path.string();
    ASSERT_EQ(r.problems.size(), 2u);
    EXPECT_EQ(r.problems[0],
              p + ":1: r.HBAO.Blur is in no section, not in [SystemSettings]; ignored");
    EXPECT_EQ(r.problems[1],
              p + ":5: r.HBAO.Bias is in [OtherSettings], not in [SystemSettings]; ignored");
    EXPECT_EQ(r.applied, 2);
    const ViewSettings s = registry.Snapshot();
    EXPECT_EQ(s.parameters.radius, 3.0f);
    EXPECT_EQ(s.parameters.stepCount, StepCount::Eight);
    EXPECT_EQ(s.parameters.bias, ViewSettings{}.parameters.bias);
    EXPECT_EQ(s.parameters.blur.enable, ViewSettings{}.parameters.blur.enable);
    EXPECT_EQ(registry.WhoSet("r.HBAO.Radius"), SetBy::ConfigFile);
    std::filesystem::remove(path);
}

// The lines of a file may set a feature and its value in either order; a feature the whole file
// leaves without its value is turned off, and the report names the file and both variables.
TEST(ConfigFile, AFeatureWithoutItsValueIsTurnedOffNamingBoth) {
    const std::filesystem::path path = WriteTempFile("hbao_combination_config_test.ini",
                                                     "[SystemSettings]\n"
                                                     "r.HBAO.BackgroundAO = 1\n"
                                                     "r.HBAO.BackgroundAO.ViewDepth = 40\n"
                                                     "r.HBAO.BlurSharpnessProfile = 1\n"
                                                     "r.HBAO.BlurSharpnessProfile."
                                                     "ForegroundViewDepth = 10\n"
                                                     "r.HBAO.BlurSharpnessProfile."
                                                     "BackgroundViewDepth = 5\n");
    ConsoleRegistry registry;
    const LoadReport r = LoadConfigFile(registry, path.string(), "SystemSettings");
    ASSERT_EQ(r.problems.size(), 1u);
    EXPECT_EQ(r.problems[0], path.string() +
                                 ": r.HBAO.BlurSharpnessProfile is on, so "
                                 "r.HBAO.BlurSharpnessProfile.BackgroundViewDepth must be > "
                                 "r.HBAO.BlurSharpnessProfile.ForegroundViewDepth (10); it is 5; "
                                 "r.HBAO.BlurSharpnessProfile is turned off");
    const ViewSettings s = registry.Snapshot();
    EXPECT_TRUE(s.parameters.backgroundAO.enable);
    EXPECT_FALSE(s.parameters.blur.sharpnessProfile.enable);
    EXPECT_TRUE(ValidateParameters(s.parameters).Ok());
    std::filesystem::remove(path);
}

// At the console each set is complete in itself: a switch whose value is missing is refused
// with the value's name, and so is clearing the value of a feature that is on.
TEST(ConsoleVariables, AConsoleSetThatLeavesAFeatureWithoutItsValueIsRefused) {
    ConsoleRegistry registry;
    SetResult r = registry.Set("r.HBAO.DepthThreshold", "1", SetBy::Console);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.message,
              "r.HBAO.DepthThreshold: '1' is refused: r.HBAO.DepthThreshold is on, so "
              "r.HBAO.DepthThreshold.MaxViewDepth must be > 0; it is 0; kept false");
    EXPECT_FALSE(registry.Snapshot().parameters.depthThreshold.enable);
    EXPECT_EQ(registry.WhoSet("r.HBAO.DepthThreshold"), SetBy::Default);

    ASSERT_TRUE(registry.Set("r.HBAO.DepthThreshold.MaxViewDepth", "50", SetBy::Console).ok);
    ASSERT_TRUE(registry.Set("r.HBAO.DepthThreshold", "on", SetBy::Console).ok);
    r = registry.Set("r.HBAO.DepthThreshold.MaxViewDepth", "0", SetBy::Console);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.message,
              "r.HBAO.DepthThreshold.MaxViewDepth: '0' is refused: r.HBAO.DepthThreshold is on, "
              "so r.HBAO.DepthThreshold.MaxViewDepth must be > 0; it is 0; kept 50");
    EXPECT_EQ(registry.Snapshot().parameters.depthThreshold.maxViewDepth, 50.0f);
    EXPECT_TRUE(ValidateParameters(registry.Snapshot().parameters).Ok());
}

// Whatever each variable accepts, what the registry settles on is what ValidateParameters
// accepts: every switch turned on with every field at its default, at its low bound or at an
// order-breaking value, one after another.
TEST(ConsoleVariables, SettledValuesAreAlwaysValidParameters) {
    std::vector<const ConsoleVariable*> switches, fields;
    for (const ConsoleVariable& v : ConsoleVariables()) {
        if (v.parameter == ParameterId::None) continue;
        if (v.type == ValueType::Bool) switches.push_back(&v);
        if (v.type == ValueType::Float) fields.push_back(&v);
    }
    for (const ConsoleVariable* field : fields) {
        for (const double value : {field->minimum, field->minimum + 1.0, field->maximum}) {
            ConsoleRegistry registry;
            std::vector<std::pair<std::string, std::string>> values;
            for (const ConsoleVariable* s : switches)
                values.emplace_back(s->name, "1");
            char text[64];
            std::snprintf(text, sizeof(text), "%.17g", value);
            values.emplace_back(field->name, text);
            registry.SetAll(values, SetBy::ConfigFile);
            const Result r = ValidateParameters(registry.Snapshot().parameters);
            EXPECT_TRUE(r.Ok()) << field->name << " = " << text << ": " << r.detail;
        }
    }
}

// Editors on Windows start a UTF-8 file with a byte-order mark; a comment or a value may run past
// any line length. Either is read as written, and the line numbers stay the file's.
TEST(ConfigFile, AByteOrderMarkIsSkippedAndLongLinesAreReadWhole) {
    const std::string zeros(300, '0');
    const std::string path = WriteTempFile("hbao_long_config_test.ini",
                                           "\xEF\xBB\xBF[SystemSettings]\n"  // 1
                                           "; " +
                                               std::string(500, '-') +
                                               "\n"  // 2
                                               "r.HBAO.Radius = " +
                                               zeros +
                                               "2.5\n"  // 3
                                               "r.HBAO.Bias = 0.2" +
                                               std::string(400, ' ') +
                                               "; why\n"  // 4
                                               "r.HBAO.Radios = " +
                                               zeros +
                                               "\n"                       // 5
                                               "r.HBAO.StepCount = 8\n")  // 6
                                 .string();
    ConsoleRegistry registry;
    const LoadReport r = LoadConfigFile(registry, path, "SystemSettings");
    ASSERT_EQ(r.problems.size(), 1u) << r.problems.front();
    EXPECT_EQ(r.problems[0], path + ":5: unknown console variable 'r.HBAO.Radios'");
    EXPECT_EQ(r.applied, 3);
    const ViewSettings s = registry.Snapshot();
    EXPECT_EQ(s.parameters.radius, 2.5f) << "the value was read whole";
    EXPECT_EQ(s.parameters.bias, 0.2f);
    EXPECT_EQ(s.parameters.stepCount, StepCount::Eight);
    std::filesystem::remove(path);
}

// Only a regular file is opened: a FIFO would block start-up until something wrote to it, and a
// folder "opens" and reads as an empty file, so a wrong --config would pass unnoticed.
TEST(ConfigFile, OnlyARegularFileIsOpened) {
    ConsoleRegistry registry;
    const std::string folder = std::filesystem::temp_directory_path().string();
    LoadReport r = LoadConfigFile(registry, folder, "SystemSettings");
    EXPECT_FALSE(r.opened);
    EXPECT_FALSE(r.Ok());
    ASSERT_EQ(r.problems.size(), 1u);
    EXPECT_EQ(r.problems[0], folder + ": is not a regular file (a folder)");
    r = LoadQualityPresets(registry, folder);
    EXPECT_FALSE(r.Ok());

    const testing::TestFifo fifo("hbao_config_test.fifo");
    ASSERT_TRUE(fifo.made());
    EXPECT_TRUE(fifo.ReturnsWithoutAWriter([&] {
        r = LoadConfigFile(registry, fifo.path(), "SystemSettings");
    })) << "LoadConfigFile waited for a writer on a FIFO";
    EXPECT_FALSE(r.opened);
    ASSERT_EQ(r.problems.size(), 1u);
    EXPECT_EQ(r.problems[0], fifo.path() + ": is not a regular file (a FIFO)");
    EXPECT_TRUE(fifo.ReturnsWithoutAWriter([&] { r = LoadQualityPresets(registry, fifo.path()); }))
        << "LoadQualityPresets waited for a writer on a FIFO";
    EXPECT_FALSE(r.opened);
}

// What the console prints of a number reads back as exactly that number, and a refusal's bounds
// are exactly the variable's: a value just past a bound never prints as the bound.
TEST(ConsoleVariables, ValuesAndBoundsPrintExactly) {
    for (const ConsoleVariable& v : ConsoleVariables()) {
        if (v.type != ValueType::Float) continue;
        SCOPED_TRACE(v.name);
        const std::string accepted = AcceptedValues(v);
        const size_t comma = accepted.find(", ");
        ASSERT_NE(comma, std::string::npos) << accepted;
        EXPECT_EQ(std::strtod(accepted.c_str() + 1, nullptr), v.minimum) << accepted;
        if (v.maximum < kUnboundedParameter) {
            EXPECT_EQ(std::strtod(accepted.c_str() + comma + 2, nullptr), v.maximum) << accepted;
        }
        // A value with more digits than %g prints reads back as the float the field holds.
        ViewSettings s;
        const double inside = v.maximum < kUnboundedParameter
                                  ? v.minimum + (v.maximum - v.minimum) / 3.0
                                  : v.minimum + 1.0 / 3.0;
        char text[32];
        std::snprintf(text, sizeof(text), "%.9g", inside);
        ASSERT_TRUE(SetConsoleVariable(s, v.name, text).ok) << text;
        const std::string printed = FormatValue(v, s);
        EXPECT_EQ(std::strtof(printed.c_str(), nullptr), static_cast<float>(v.get(s)))
            << printed << " for " << text;
    }
}

// The README's table is where a technical artist looks variables up: it is the generated one, so
// it cannot drift from the declarations (refresh it with hbao_cvar_table).
TEST(ConsoleVariables, ReadmeTableIsTheGeneratedOne) {
    std::ifstream in(HBAO_README);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string begin =
        "<!-- cvar-table-begin: generated by hbao_cvar_table, do not edit -->\n";
    const size_t from = text.find(begin), to = text.find("<!-- cvar-table-end -->");
    ASSERT_NE(from, std::string::npos);
    ASSERT_NE(to, std::string::npos);
    EXPECT_EQ(text.substr(from + begin.size(), to - from - begin.size()), ConsoleVariableTable());
    for (const ConsoleVariable& v : ConsoleVariables())
        EXPECT_NE(text.find(std::string("| `") + v.name + "` |"), std::string::npos) << v.name;
}

// plugin.json names the version the library was built as.
TEST(PluginDescriptor, VersionMatchesTheLibrary) {
    std::ifstream in(HBAO_PLUGIN_DESCRIPTOR);
    ASSERT_TRUE(in.good());
    const nlohmann::json descriptor = nlohmann::json::parse(in);
    const Version v = GetLibraryVersion();
    EXPECT_EQ(
        descriptor.at("version").get<std::string>(),
        std::to_string(v.major) + "." + std::to_string(v.minor) + "." + std::to_string(v.patch));
    EXPECT_EQ(descriptor.at("consoleVariablePrefix").get<std::string>(), "r.HBAO.");
    for (const auto& file : descriptor.at("configFiles")) {
        EXPECT_TRUE(std::filesystem::exists(
            std::filesystem::path(HBAO_PLUGIN_DESCRIPTOR).parent_path() / file.get<std::string>()))
            << file;
    }
}

}  // namespace
}  // namespace hbao::plugin

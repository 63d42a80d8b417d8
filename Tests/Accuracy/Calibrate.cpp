// Calibration of the quality presets against the ray-traced ground truth: for each preset's
// StepCount and blur, the SmallScaleAO, LargeScaleAO, PowerExponent and Bias that bring HBAO+
// closest to the ground truth (the highest mean over the training views of their PSNR over the
// covered pixels: each view's error counts relative to its own, so that a view no screen-space
// method gets right, 2CylinderEngine with its hidden parts, does not decide the fit alone), with
// every preset given the mean brightness of High (StepCount 8) so that switching presets changes
// the noise and not the look. Then every preset, with the original's
// values and with the fitted ones, rendered through the plugin on the training views and on
// held-out scenes it never saw: error against the ground truth and GPU time, measured in this run.
// Writes calibration.json (the fitted values, which Config/HBAOQualityPresets.ini must hold, and
// every row); make_results.py tabulates it. Figures, not a test; its quick run is one
// (Tests/Accuracy/CMakeLists.txt).
//
// How the fit is fast: for a given Bias, StepCount and blur, HBAO+'s AO before the power is
// 1 - SmallScaleAO * Ks - LargeScaleAO * Kl, where Ks and Kl are the blurred sums of the nearest
// and of the other samples' terms (the blur's weights depend on depth alone, so it is linear),
// until the shader's clamp at 0, which only the most occluded pixels reach. Ks and Kl come from
// two runs of the CPU reference on the view's depth buffer with one weight 1e-3 and the other 0
// (the clamp never acts there), so each candidate of the search costs arithmetic per pixel, not a
// render: clamp(1 - ss * Ks - ls * Kl, 0, 1)^PowerExponent. Bias changes the terms themselves and
// is searched on a grid; the other three by Nelder-Mead from the original's values. What the fit
// approximates (the clamp's place) the final rows do not: they are the plugin's own output.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <glm/geometric.hpp>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "AccuracyTools.h"
#include "AccuracyViews.h"
#include "CommandLine.h"
#include "GroundTruth.h"
#include "Reference/Reference.h"

namespace {

using namespace hbao;
using accuracy::CvarList;
using accuracy::View;
using mini::Image;

constexpr double kProbeWeight = 1e-3;

// A preset's cost-setting variables; the look (Bias, SmallScaleAO, LargeScaleAO,
// PowerExponent) is what the calibration fits. Ultra is High with FP32 depths, which changes
// results by under 1/255 (the conformance suite's FP16 and FP32 tolerances are the same): it
// takes High's fit.
struct Preset {
    const char* name;
    StepCount steps;
    uint32_t blurRadius;
    DepthStorage storage;
    const char* fitFrom;  // the preset whose fit it shares, or null
};
constexpr Preset kPresets[] = {
    {"Low", StepCount::Four, 2, DepthStorage::FP16, nullptr},
    {"Medium", StepCount::Four, 4, DepthStorage::FP16, nullptr},
    {"High", StepCount::Eight, 4, DepthStorage::FP16, nullptr},
    {"Ultra", StepCount::Eight, 4, DepthStorage::FP32, "High"},
};

struct Look {
    double bias = 0.1, smallScale = 1.0, largeScale = 1.0, power = 2.0;  // the original's
};

// One view at one radius (its ground truth and depth buffer), with the truth over its covered
// pixels and the fit's decompositions there.
struct ViewData {
    View view;
    accuracy::PreparedView prepared;
    std::vector<double> truth;  // covered pixels only
    // [preset][bias]: Ks and Kl over the covered pixels.
    std::vector<std::vector<std::array<std::vector<float>, 2>>> terms;
};

Parameters ProbeParameters(const Preset& preset, double radius, double bias, bool small) {
    Parameters p;
    p.radius = static_cast<float>(radius);
    p.bias = static_cast<float>(bias);
    p.stepCount = preset.steps;
    p.depthStorage = preset.storage;
    p.blur.enable = preset.blurRadius > 0;
    p.blur.radius = preset.blurRadius == 2 ? BlurRadius::Two : BlurRadius::Four;
    p.powerExponent = 1.0f;
    p.smallScaleAO = small ? static_cast<float>(kProbeWeight) : 0.0f;
    p.largeScaleAO = small ? 0.0f : static_cast<float>(kProbeWeight);
    return p;
}

// Ks or Kl of a view: the reference's final AO with one weight at kProbeWeight.
std::vector<float> ProbeTerm(const accuracy::PreparedView& v, const Preset& preset, double bias,
                             bool small) {
    reference::Inputs inputs;
    inputs.depth.type = DepthType::HardwareDepths;
    inputs.depth.projection = v.camera.ForLibrary();
    inputs.depthTexture = &v.depth;
    reference::Image<reference::Float4> target(v.depth.width, v.depth.height);
    reference::Output output{OutputDesc{}, &target};
    reference::Intermediates passes;
    const Result r =
        reference::Render(inputs, ProbeParameters(preset, v.radius, bias, small), output, &passes);
    if (!r) throw std::runtime_error(v.tag + ": reference: " + r.detail);
    std::vector<float> k;
    for (size_t i = 0; i < v.covered.texels.size(); ++i)
        if (v.covered.texels[i] != 0)
            k.push_back(static_cast<float>((1.0 - passes.finalAO.texels[i]) / kProbeWeight));
    return k;
}

// The fit's model of the views' AO: the mean over views of the log of their mean squared error
// against the truth (minus the mean PSNR / 10 log10(e)), and of their mean AO.
struct ModelScore {
    double logMse = 0.0, mean = 0.0;
    double MeanPsnr() const { return -10.0 * logMse / std::log(10.0); }
};
ModelScore Score(const std::vector<ViewData>& views, size_t preset, size_t bias, const Look& l) {
    ModelScore s;
    for (const ViewData& v : views) {
        const std::vector<float>& ks = v.terms[preset][bias][0];
        const std::vector<float>& kl = v.terms[preset][bias][1];
        double squares = 0.0, sum = 0.0;
        for (size_t i = 0; i < ks.size(); ++i) {
            const double linear =
                std::clamp(1.0 - l.smallScale * ks[i] - l.largeScale * kl[i], 0.0, 1.0);
            const double ao = std::pow(linear, l.power);
            squares += (ao - v.truth[i]) * (ao - v.truth[i]);
            sum += ao;
        }
        const double n = double(std::max<size_t>(ks.size(), 1));
        s.logMse += std::log(std::max(squares / n, 1e-12));
        s.mean += sum / n;
    }
    s.logMse /= double(views.size());
    s.mean /= double(views.size());
    return s;
}

// Nelder-Mead over (SmallScaleAO, LargeScaleAO, PowerExponent), each kept in its range.
Look Minimise(const std::function<double(const Look&)>& loss, Look start) {
    const auto clampLook = [](Look l) {
        l.smallScale = std::clamp(l.smallScale, 0.0, 2.0);
        l.largeScale = std::clamp(l.largeScale, 0.0, 2.0);
        l.power = std::clamp(l.power, 1.0, 4.0);
        return l;
    };
    const auto at = [&](const std::array<double, 3>& x) {
        Look l = start;
        l.smallScale = x[0];
        l.largeScale = x[1];
        l.power = x[2];
        return clampLook(l);
    };
    std::array<std::array<double, 3>, 4> simplex;
    simplex[0] = {start.smallScale, start.largeScale, start.power};
    for (int i = 0; i < 3; ++i) {
        simplex[i + 1] = simplex[0];
        simplex[i + 1][i] += i == 2 ? 0.5 : 0.25;
    }
    std::array<double, 4> value;
    for (int i = 0; i < 4; ++i)
        value[i] = loss(at(simplex[i]));
    for (int iteration = 0; iteration < 300; ++iteration) {
        std::array<int, 4> order = {0, 1, 2, 3};
        std::sort(order.begin(), order.end(), [&](int a, int b) { return value[a] < value[b]; });
        const int best = order[0], worst = order[3], second = order[2];
        if (value[worst] - value[best] < 1e-10) break;
        std::array<double, 3> centroid{};
        for (int i : {order[0], order[1], order[2]})
            for (int d = 0; d < 3; ++d)
                centroid[d] += simplex[i][d] / 3.0;
        const auto along = [&](double t) {
            std::array<double, 3> x;
            for (int d = 0; d < 3; ++d)
                x[d] = centroid[d] + t * (simplex[worst][d] - centroid[d]);
            return x;
        };
        const std::array<double, 3> reflected = along(-1.0);
        const double fr = loss(at(reflected));
        if (fr < value[best]) {
            const std::array<double, 3> expanded = along(-2.0);
            const double fe = loss(at(expanded));
            simplex[worst] = fe < fr ? expanded : reflected;
            value[worst] = std::min(fe, fr);
        } else if (fr < value[second]) {
            simplex[worst] = reflected;
            value[worst] = fr;
        } else {
            const std::array<double, 3> contracted = along(0.5);
            const double fc = loss(at(contracted));
            if (fc < value[worst]) {
                simplex[worst] = contracted;
                value[worst] = fc;
            } else {
                for (int i = 0; i < 4; ++i) {
                    if (i == best) continue;
                    for (int d = 0; d < 3; ++d)
                        simplex[i][d] = simplex[best][d] + 0.5 * (simplex[i][d] - simplex[best][d]);
                    value[i] = loss(at(simplex[i]));
                }
            }
        }
    }
    int best = 0;
    for (int i = 1; i < 4; ++i)
        if (value[i] < value[best]) best = i;
    return at(simplex[best]);
}

CvarList CvarsOf(const Preset& preset, const Look& look, double radius) {
    return {{"r.HBAO.Radius", std::to_string(radius)},
            {"r.HBAO.StepCount", preset.steps == StepCount::Eight ? "8" : "4"},
            {"r.HBAO.Blur", preset.blurRadius > 0 ? "1" : "0"},
            {"r.HBAO.BlurRadius", preset.blurRadius == 2 ? "2" : "4"},
            {"r.HBAO.DepthStorage", preset.storage == DepthStorage::FP32 ? "FP32" : "FP16"},
            {"r.HBAO.Bias", std::to_string(look.bias)},
            {"r.HBAO.SmallScaleAO", std::to_string(look.smallScale)},
            {"r.HBAO.LargeScaleAO", std::to_string(look.largeScale)},
            {"r.HBAO.PowerExponent", std::to_string(look.power)}};
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"HBAO+ quality presets calibrated against the ray-traced ground truth"};
    accuracy::RunOptions run;
    std::string out = "calibration";
    std::vector<std::string> heldOut;
    bool quick = false;
    accuracy::AddRunOptions(app, &run);
    app.add_option("--held-out", heldOut, "a scene the fit does not see (glTF), auto camera")
        ->check(CLI::ExistingFile);
    app.add_option("--out", out, "folder for calibration.json");
    app.add_flag("--quick", quick, "two training views, one radius, three biases (a smoke run)");
    CLI11_PARSE(app, argc, argv);
    std::filesystem::create_directories(out);
    const uint32_t width = run.width, height = run.height, frames = run.frames, rays = run.rays;

    try {
        const std::unique_ptr<mini::MiniEngine> started = accuracy::MakeEngine(run);
        mini::MiniEngine& engine = *started;
        const std::string device = engine.Device().properties().deviceName;
        std::printf("device %s, %ux%u, %u rays per pixel\n", device.c_str(), width, height, rays);

        std::vector<View> training = accuracy::TrainingViews();
        std::vector<double> biases = {0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35};
        if (quick) {
            training.resize(2);
            for (View& v : training)
                v.radii.resize(1);
            biases = {0.0, 0.1, 0.2};
        }
        std::vector<View> held;
        for (const std::string& path : heldOut)
            held.push_back({path, "auto",
                            quick ? std::vector<double>{0.05} : std::vector<double>{0.02, 0.05},
                            true});

        // Each view at each radius: the ground truth, the depth buffer and (training views) the
        // fit's terms.
        accuracy::ViewWalker walker(engine, run);
        const auto prepare = [&](const std::vector<View>& list, bool decompose) {
            std::vector<ViewData> result;
            walker.Walk(list, [&](accuracy::PreparedView& prepared) {
                ViewData v;
                v.view = *prepared.view;
                v.prepared = std::move(prepared);
                v.prepared.view = nullptr;  // the list's, not this copy's
                const accuracy::PreparedView& p = v.prepared;
                for (size_t i = 0; i < p.covered.texels.size(); ++i)
                    if (p.covered.texels[i] != 0) v.truth.push_back(p.truth.texels[i]);
                if (decompose) {
                    v.terms.resize(std::size(kPresets));
                    for (size_t k = 0; k < std::size(kPresets); ++k) {
                        if (kPresets[k].fitFrom != nullptr) continue;
                        v.terms[k].resize(biases.size());
                        // Two reference runs at a time: one a core.
                        for (size_t b = 0; b < biases.size(); ++b) {
                            std::thread small([&] {
                                v.terms[k][b][0] = ProbeTerm(p, kPresets[k], biases[b], true);
                            });
                            v.terms[k][b][1] = ProbeTerm(p, kPresets[k], biases[b], false);
                            small.join();
                        }
                    }
                }
                result.push_back(std::move(v));
            });
            return result;
        };
        std::vector<ViewData> trainingData = prepare(training, true);
        std::vector<ViewData> heldData = prepare(held, false);

        // The fit: High first, free; the others held to High's mean brightness.
        std::vector<Look> looks(std::size(kPresets));
        std::vector<ModelScore> fitted(std::size(kPresets)), original(std::size(kPresets));
        double targetMean = -1.0;
        const size_t high = 2;
        const size_t fitOrder[] = {high, 0, 1};
        for (size_t p : fitOrder) {
            const size_t originalBias =
                std::find(biases.begin(), biases.end(), 0.1) - biases.begin();
            original[p] = Score(trainingData, p, originalBias, Look{});
            double bestLoss = 1e300;
            for (size_t b = 0; b < biases.size(); ++b) {
                const auto loss = [&](const Look& l) {
                    const ModelScore s = Score(trainingData, p, b, l);
                    const double off = targetMean < 0.0 ? 0.0 : s.mean - targetMean;
                    // An AO mean 0.001 off costs as much as 0.04 dB of mean PSNR.
                    return s.logMse + 1e4 * off * off;
                };
                for (const Look& start : {Look{}, Look{0.1, 1.0, 1.0, 1.0}}) {
                    Look l = Minimise(loss, start);
                    l.bias = biases[b];
                    const double value = loss(l);
                    if (value < bestLoss) {
                        bestLoss = value;
                        looks[p] = l;
                        fitted[p] = Score(trainingData, p, b, l);
                    }
                }
            }
            if (p == high) targetMean = fitted[p].mean;
            std::printf(
                "fit %-7s Bias %.2f SmallScaleAO %.3f LargeScaleAO %.3f PowerExponent "
                "%.3f: model mean PSNR %.2f dB (original %.2f), mean AO %.4f (original "
                "%.4f)\n",
                kPresets[p].name, looks[p].bias, looks[p].smallScale, looks[p].largeScale,
                looks[p].power, fitted[p].MeanPsnr(), original[p].MeanPsnr(), fitted[p].mean,
                original[p].mean);
            // The search starts from the original's values, so High (free) fitting worse than
            // them is a bug; the others are held to High's mean, which the original's need not
            // meet.
            if (fitted[p].MeanPsnr() < original[p].MeanPsnr() - 1e-9 && p == high) {
                std::fprintf(stderr, "error: the fit of %s is worse than the original's values\n",
                             kPresets[p].name);
                return 2;
            }
        }
        for (size_t p = 0; p < std::size(kPresets); ++p) {
            if (kPresets[p].fitFrom == nullptr) continue;
            const size_t from = std::find_if(std::begin(kPresets), std::end(kPresets),
                                             [&](const Preset& q) {
                                                 return std::string(q.name) == kPresets[p].fitFrom;
                                             }) -
                                std::begin(kPresets);
            looks[p] = looks[from];
            fitted[p] = fitted[from];
            original[p] = original[from];
        }

        // Every preset, original and fitted look, through the plugin: error and time.
        FILE* json = std::fopen((out + "/calibration.json").c_str(), "w");
        if (json == nullptr) throw std::runtime_error("cannot write " + out + "/calibration.json");
        std::fprintf(json,
                     "{\n  \"device\": \"%s\",\n  \"width\": %u,\n  \"height\": %u,\n"
                     "  \"frames\": %u,\n  \"rays_per_pixel\": %u,\n  \"quick\": %s,\n"
                     "  \"presets\": [\n",
                     device.c_str(), width, height, frames, rays, quick ? "true" : "false");
        for (size_t p = 0; p < std::size(kPresets); ++p) {
            std::fprintf(json,
                         "    {\"name\": \"%s\", \"step_count\": %d, \"blur_radius\": %u, "
                         "\"depth_storage\": \"%s\", \"bias\": %.2f, \"small_scale_ao\": %.3f, "
                         "\"large_scale_ao\": %.3f, \"power_exponent\": %.3f, "
                         "\"model_mean_psnr\": %.4f, \"model_mean_psnr_original\": %.4f}%s\n",
                         kPresets[p].name, kPresets[p].steps == StepCount::Eight ? 8 : 4,
                         kPresets[p].blurRadius,
                         kPresets[p].storage == DepthStorage::FP32 ? "FP32" : "FP16", looks[p].bias,
                         looks[p].smallScale, looks[p].largeScale, looks[p].power,
                         fitted[p].MeanPsnr(), original[p].MeanPsnr(),
                         p + 1 < std::size(kPresets) ? "," : "");
        }
        std::fprintf(json, "  ],\n  \"rows\": [\n");
        bool firstRow = true;
        for (const auto& [set, list] :
             {std::pair{"training", &trainingData}, std::pair{"held-out", &heldData}}) {
            for (ViewData& v : *list) {
                walker.Load(v.view.scene);
                const accuracy::PreparedView& pv = v.prepared;
                for (size_t p = 0; p < std::size(kPresets); ++p) {
                    for (bool calibrated : {false, true}) {
                        const CvarList cvars =
                            CvarsOf(kPresets[p], calibrated ? looks[p] : Look{}, pv.radius);
                        // Warm-up: after the CPU work above a GPU has clocked down.
                        accuracy::RenderWithPlugin(engine, pv.camera, width, height, cvars, 1,
                                                   false);
                        const accuracy::PluginFrame frame = accuracy::RenderWithPlugin(
                            engine, pv.camera, width, height, cvars, frames, false);
                        const Image<double>& gt = pv.truth;
                        const accuracy::ErrorStats e =
                            accuracy::Compare(frame.images.ao, gt, &pv.covered);
                        double bias = 0.0, mean = 0.0;
                        for (size_t i = 0; i < gt.texels.size(); ++i) {
                            if (pv.covered.texels[i] == 0) continue;
                            bias += frame.images.ao.texels[i] - gt.texels[i];
                            mean += frame.images.ao.texels[i];
                        }
                        bias /= double(std::max<size_t>(e.pixels, 1));
                        mean /= double(std::max<size_t>(e.pixels, 1));
                        std::printf(
                            "  %-8s %-36s %-6s %-10s %7.3f ms  RMSE %.4f  PSNR %5.2f dB  "
                            "bias %+.4f  mean %.4f\n",
                            set, pv.tag.c_str(), kPresets[p].name,
                            calibrated ? "calibrated" : "original", frame.medianTotalMs, e.rmse,
                            e.psnr, bias, mean);
                        std::fprintf(json,
                                     "%s    {\"set\": \"%s\", \"scene\": \"%s\", \"camera\": "
                                     "\"%s\", \"radius\": %.6g, \"preset\": \"%s\", \"look\": "
                                     "\"%s\", \"gpu_ms\": %.6f, \"rmse\": %.6f, \"psnr\": %.3f, "
                                     "\"mean_bias\": %.6f, \"mean_ao\": %.6f}",
                                     firstRow ? "" : ",\n", set, v.view.scene.c_str(),
                                     v.view.camera.c_str(), pv.radius, kPresets[p].name,
                                     calibrated ? "calibrated" : "original", frame.medianTotalMs,
                                     e.rmse, std::isfinite(e.psnr) ? e.psnr : 999.0, bias, mean);
                        firstRow = false;
                    }
                }
            }
        }
        std::fprintf(json, "\n  ]\n}\n");
        std::fclose(json);
        std::printf("wrote %s/calibration.json\n", out.c_str());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
    return 0;
}

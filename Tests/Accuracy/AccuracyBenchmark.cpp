// Run time against error: for each view (the bundled courtyard, a model of Debian's
// assimp-testmodels, two procedural scenes) and radius, every configuration of StepCount 4/8,
// blur off/2/4, FP16/FP32 and one/two layers, and classic HBAO, measured for GPU time (median over
// frames, in this run, on this device) and error against the ray-traced ground truth and the
// converged estimator on the same depth buffer. Bias 0 and PowerExponent 1 throughout (the
// ground truth's quantity), normals rebuilt from depth by every estimator. Writes JSON and, per
// view, the AO images and error heat maps; plot_time_vs_error.py draws the plot. Figures, not a
// test.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "AccuracyTools.h"
#include "AccuracyViews.h"
#include "CommandLine.h"
#include "ConvergedEstimator.h"
#include "GroundTruth.h"
#include "MiniImageCopy.h"
#include "PngWriter.h"

namespace {

using namespace hbao;
using accuracy::CvarList;
using accuracy::ErrorStats;
using accuracy::View;
using mini::Image;

struct Config {
    std::string name;
    CvarList cvars;
    bool classic = false;
    StepCount classicSteps = StepCount::Four;
};

std::vector<Config> Configs() {
    std::vector<Config> configs;
    for (const char* steps : {"4", "8"})
        for (const char* blur : {"off", "2", "4"})
            for (const char* storage : {"FP16", "FP32"})
                for (const char* layers : {"1", "2"}) {
                    Config c;
                    c.name = std::string("steps") + steps + "-blur" + blur + "-" + storage +
                             (layers[0] == '2' ? "-dual" : "");
                    c.cvars = {{"r.HBAO.StepCount", steps},
                               {"r.HBAO.Blur", blur[0] == 'o' ? "0" : "1"},
                               {"r.HBAO.DepthStorage", storage},
                               {"r.HBAO.DualLayer", layers[0] == '2' ? "1" : "0"}};
                    if (blur[0] != 'o') c.cvars.emplace_back("r.HBAO.BlurRadius", blur);
                    configs.push_back(c);
                }
    // Classic HBAO's shader has its step count compiled in (4, as HBAO+'s default), so only that
    // one is a fair baseline.
    configs.push_back({"classic-hbao-steps4", {}, true, StepCount::Four});
    return configs;
}

// |a - b| as a heat map: black 0, then blue, magenta, red, yellow at `full` and beyond.
Image<mini::Float4> ErrorHeatMap(const Image<double>& a, const Image<double>& b, double full) {
    Image<mini::Float4> map(a.width, a.height);
    for (size_t i = 0; i < a.texels.size(); ++i) {
        const float t =
            static_cast<float>(std::min(1.0, std::abs(a.texels[i] - b.texels[i]) / full));
        map.texels[i] = {std::min(1.0f, 2.0f * t), std::max(0.0f, 2.0f * t - 1.0f),
                         t < 0.5f ? 2.0f * t : 2.0f - 2.0f * t, 1.0f};
    }
    return map;
}

void WriteStats(FILE* f, const char* key, const ErrorStats& s) {
    std::fprintf(f,
                 "\"%s\": {\"rmse\": %.6f, \"psnr\": %.3f, \"mean_abs\": %.6f, \"max_abs\": %.6f}",
                 key, s.rmse, std::isfinite(s.psnr) ? s.psnr : 999.0, s.meanAbs, s.maxAbs);
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"HBAO+ run time against error, against ground truth and the converged estimator"};
    accuracy::RunOptions run;
    std::string out = "accuracy";
    bool quick = false;
    accuracy::AddRunOptions(app, &run);
    app.add_option("--out", out, "folder for the JSON, images and heat maps");
    app.add_flag("--quick", quick, "one radius per view and four configurations (a smoke run)");
    CLI11_PARSE(app, argc, argv);
    std::filesystem::create_directories(out);
    const uint32_t width = run.width, height = run.height, frames = run.frames, rays = run.rays;

    try {
        const std::unique_ptr<mini::MiniEngine> started = accuracy::MakeEngine(run);
        mini::MiniEngine& engine = *started;
        const std::string device = engine.Device().properties().deviceName;
        std::printf("device %s, %ux%u, %u frames per configuration, %u rays per pixel\n",
                    device.c_str(), width, height, frames, rays);
        accuracy::ClassicHBAO classic(engine);

        std::vector<View> views = accuracy::TrainingViews();
        std::vector<Config> configs = Configs();
        if (quick) {
            for (View& v : views)
                v.radii.resize(1);
            configs = {configs[0], configs[10], configs[13], configs.back()};
        }

        FILE* json = std::fopen((out + "/accuracy.json").c_str(), "w");
        if (json == nullptr) throw std::runtime_error("cannot write " + out + "/accuracy.json");
        std::fprintf(json,
                     "{\n  \"device\": \"%s\",\n  \"width\": %u,\n  \"height\": %u,\n"
                     "  \"frames\": %u,\n  \"rays_per_pixel\": %u,\n  \"rows\": [\n",
                     device.c_str(), width, height, frames, rays);
        bool firstRow = true;
        accuracy::ViewWalker walker(engine, run);
        walker.Walk(views, [&](accuracy::PreparedView& v) {
            const View& view = *v.view;
            const double radius = v.radius;
            const std::string& tag = v.tag;
            const mini::ViewCamera& camera = v.camera;
            const Image<double>& gt = v.truth;
            const Image<uint8_t>& covered = v.covered;
            const reference::Image<float>& depth = v.depth;
            const CvarList common = {{"r.HBAO.Radius", std::to_string(radius)},
                                     {"r.HBAO.Bias", "0"},
                                     {"r.HBAO.PowerExponent", "1"}};
            groundtruth::ConvergedInputs inputs;
            inputs.depth.projection = camera.ForLibrary();
            inputs.depthTexture = &depth;
            groundtruth::ConvergedSettings settings;
            settings.radius = static_cast<float>(radius);
            const groundtruth::ConvergedResult converged =
                groundtruth::RunConvergedEstimator(inputs, settings);
            if (!converged.result)
                throw std::runtime_error(std::string("converged: ") + converged.result.detail);
            const Image<double> convergedAO = groundtruth::ToMiniImage(converged.ao);
            const ErrorStats convergedVsTruth = accuracy::Compare(convergedAO, gt, &covered);
            std::printf("  converged estimator vs ground truth: RMSE %.4f\n",
                        convergedVsTruth.rmse);
            mini::WriteGrey(out + "/" + tag + "-ground-truth.png", gt);
            mini::WriteGrey(out + "/" + tag + "-converged.png", convergedAO);

            // The ground truth and the converged estimator above are seconds of CPU work, over
            // which a GPU clocks down (an H100's SM clock sits at 345 MHz and takes up to a second
            // of load to reach 1980 MHz: Tests/Benchmarks/Results/pass_profile.md). Keep it busy
            // for 1.5 s first, or the first configurations timed read slow.
            {
                CvarList warm = common;
                warm.insert(warm.end(), configs.front().cvars.begin(), configs.front().cvars.end());
                const auto start = std::chrono::steady_clock::now();
                do {
                    accuracy::RenderWithPlugin(engine, camera, width, height, warm, frames, false);
                } while (std::chrono::steady_clock::now() - start <
                         std::chrono::milliseconds(1500));
            }
            for (const Config& config : configs) {
                Image<double> ao;
                double ms = 0.0;
                if (config.classic) {
                    Parameters p;
                    p.radius = static_cast<float>(radius);
                    p.bias = 0.0f;
                    p.powerExponent = 1.0f;
                    p.stepCount = config.classicSteps;
                    ao = classic.Render(camera, width, height, p, frames, &ms);
                } else {
                    CvarList cvars = common;
                    cvars.insert(cvars.end(), config.cvars.begin(), config.cvars.end());
                    // Untimed first: this configuration's pipelines are made in its first frame.
                    accuracy::RenderWithPlugin(engine, camera, width, height, cvars, frames, false);
                    accuracy::PluginFrame frame = accuracy::RenderWithPlugin(
                        engine, camera, width, height, cvars, frames, false);
                    ao = std::move(frame.images.ao);
                    ms = frame.medianTotalMs;
                }
                const ErrorStats vsTruth = accuracy::Compare(ao, gt, &covered);
                const ErrorStats vsConverged = accuracy::Compare(ao, convergedAO, &covered);
                std::printf("  %-26s %8.3f ms  vs truth RMSE %.4f  vs converged RMSE %.4f\n",
                            config.name.c_str(), ms, vsTruth.rmse, vsConverged.rmse);
                if (config.name == "steps4-blur4-FP16" || config.name == "classic-hbao-steps4") {
                    mini::WriteGrey(out + "/" + tag + "-" + config.name + ".png", ao);
                    mini::WriteRgb(out + "/" + tag + "-" + config.name + "-error.png",
                                   ErrorHeatMap(ao, gt, 0.25));
                }
                std::fprintf(json,
                             "%s    {\"scene\": \"%s\", \"camera\": \"%s\", \"radius\": %.6g, "
                             "\"config\": \"%s\", \"gpu_ms\": %.6f, ",
                             firstRow ? "" : ",\n", view.scene.c_str(), view.camera.c_str(), radius,
                             config.name.c_str(), ms);
                WriteStats(json, "vs_ground_truth", vsTruth);
                std::fprintf(json, ", ");
                WriteStats(json, "vs_converged", vsConverged);
                std::fprintf(json, ", ");
                WriteStats(json, "converged_vs_ground_truth", convergedVsTruth);
                std::fprintf(json, "}");
                firstRow = false;
            }
        });
        std::fprintf(json, "\n  ]\n}\n");
        std::fclose(json);
        std::printf("wrote %s/accuracy.json\n", out.c_str());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
    return 0;
}

// The views and configurations every backend's benchmark measures, so their figures compare: the
// procedural courtyard from three cameras (its usual view, one with no sky, one with three
// quarters sky), ray cast at the benchmark's size in the backend's convention.
#pragma once

#include <hbao/HBAO.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "ProceduralScene.h"

namespace hbao::testing {

struct BenchmarkView {
    const char* name;
    glm::dvec3 eye, target;
};

inline constexpr BenchmarkView kBenchmarkViews[] = {{"courtyard", {-2, 3, -6}, {0, 1, 4}},
                                                    {"0%sky", {0, 8, -2}, {0, 0, 4}},
                                                    {"75%sky", {0, 1, -6}, {0, 6.0, 4}}};

// The configurations timed on a view: the default (StepCount 4, blur 4, FP16, one layer, radius
// 2, overwrite blend) everywhere, on the courtyard each of its settings changed in turn, and the
// multiply blend on the courtyard and the 75 %-sky view (where it writes no unoccluded pixel).
struct BenchmarkConfig {
    const char* name;
    Parameters parameters;
    bool dualLayer;  // the view's second depth layer is bound
    BlendMode blendMode = BlendMode::OverwriteRGB;
};
inline std::vector<BenchmarkConfig> BenchmarkConfigs(const BenchmarkView& v) {
    Parameters base;
    base.radius = 2.0f;
    std::vector<BenchmarkConfig> configs = {{"steps4-blur4-fp16", base, false}};
    if (std::string(v.name) == "courtyard") {
        Parameters p = base;
        p.stepCount = StepCount::Eight;
        configs.push_back({"steps8-blur4-fp16", p, false});
        p = base;
        p.blur.enable = false;
        configs.push_back({"steps4-noblur-fp16", p, false});
        p = base;
        p.depthStorage = DepthStorage::FP32;
        configs.push_back({"steps4-blur4-fp32", p, false});
        p = base;
        p.enableDualLayerAO = true;
        configs.push_back({"steps4-blur4-fp16-dual", p, true});
    }
    if (std::string(v.name) == "courtyard" || std::string(v.name) == "75%sky")
        configs.push_back({"steps4-blur4-fp16-multiply", base, false, BlendMode::MultiplyRGB});
    return configs;
}

// The median of a benchmark's samples (the upper one of an even count); 0 when there are none.
inline double Median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// One configuration's frames as a D3D benchmark prints them: each frame's timings collected, then
// one row of the medians, in total and per pass.
struct TimedFrames {
    std::vector<double> totals;
    std::vector<std::string> passNames;
    std::vector<std::vector<double>> passMs;
    void Add(const PassTimings& t) {
        totals.push_back(t.totalMilliseconds);
        passMs.resize(t.count);
        passNames.resize(t.count);
        for (uint32_t i = 0; i < t.count; ++i) {
            passNames[i] = t.passes[i].pass;
            passMs[i].push_back(t.passes[i].milliseconds);
        }
    }
    // "size configuration total-ms wall-ms  pass ms ...", under the header the benchmarks print.
    std::string Row(const std::string& size, const std::string& configuration, double wallMs) const;
};

// false (with the message on stderr) when `size` is not WxH.
inline bool ParseBenchmarkSize(const std::string& size, uint32_t* w, uint32_t* h) {
    if (std::sscanf(size.c_str(), "%ux%u", w, h) != 2 || *w == 0 || *h == 0) {
        std::fprintf(stderr, "error: --size %s: expected WxH\n", size.c_str());
        return false;
    }
    return true;
}

inline std::string TimedFrames::Row(const std::string& size, const std::string& configuration,
                                    double wallMs) const {
    char row[512];
    int n = std::snprintf(row, sizeof(row), "%-10s %-34s %9.4f %9.3f  ", size.c_str(),
                          configuration.c_str(), Median(totals), wallMs);
    for (size_t i = 0; i < passNames.size() && n < 480; ++i)
        n += std::snprintf(row + n, sizeof(row) - size_t(n), " %s %.4f", passNames[i].c_str(),
                           Median(passMs[i]));
    return row;
}

// The view's camera and its ray-cast depth buffers; prints the sky fraction.
inline scenes::RenderedScene RenderBenchmarkView(const BenchmarkView& v,
                                                 scenes::Convention convention, uint32_t w,
                                                 uint32_t h, scenes::Camera* camera) {
    *camera = scenes::LookAt(convention, v.eye, v.target, 60, double(w) / h, 0.1, 200);
    std::printf("ray-casting %s at %ux%u...\n", v.name, w, h);
    std::fflush(stdout);
    scenes::RenderedScene scene =
        scenes::Render(scenes::Courtyard(), *camera, {w, h, 1, 0.0f, 1.0f});
    size_t sky = 0;
    for (uint8_t hit : scene.hit.texels)
        sky += hit == 0;
    std::printf("  sky fraction %.1f%%\n", 100.0 * double(sky) / double(scene.hit.texels.size()));
    return scene;
}

}  // namespace hbao::testing

#include "BenchmarkViews.h"
#include <cmath>
#include <cstdio>
using namespace hbao::testing;
int main(int argc, char** argv) {
    uint32_t w = atoi(argv[1]), h = atoi(argv[2]);
    const auto& v = kBenchmarkViews[0];
    hbao::scenes::Camera cam;
    auto s = RenderBenchmarkView(v, hbao::scenes::Convention::Vulkan, w, h, &cam);
    double r2s = 2.0 * (1.0 / std::tan(30.0 * M_PI / 180)) * 0.5 * h;
    int bins[8] = {0}; size_t cov = 0;
    const int lim[8] = {4, 8, 12, 16, 24, 32, 64, 100000};
    for (float z : s.viewDepth.texels) {
        if (!std::isfinite(z)) continue;
        ++cov;
        double texels = r2s / z / 4.0;  // largest offset in slice texels
        for (int i = 0; i < 8; ++i) if (texels <= lim[i]) { bins[i]++; break; }
    }
    size_t acc = 0;
    for (int i = 0; i < 8; ++i) { acc += bins[i]; std::printf("  max offset <= %6d slice texels: %5.1f%% of covered\n", lim[i], 100.0 * acc / cov); }
}

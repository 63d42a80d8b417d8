// The views every backend's benchmark measures, so their figures compare: the procedural
// courtyard from three cameras (its usual view, one with no sky, one with three quarters sky),
// ray cast at the benchmark's size in the backend's convention.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

#include "ProceduralScene.h"

namespace hbao::testing {

struct BenchmarkView {
    const char* name;
    glm::dvec3 eye, target;
};

inline constexpr BenchmarkView kBenchmarkViews[] = {{"courtyard", {-2, 3, -6}, {0, 1, 4}},
                                                    {"0%sky", {0, 8, -2}, {0, 0, 4}},
                                                    {"75%sky", {0, 1, -6}, {0, 6.0, 4}}};

// false (with the message on stderr) when `size` is not WxH.
inline bool ParseBenchmarkSize(const std::string& size, uint32_t* w, uint32_t* h) {
    if (std::sscanf(size.c_str(), "%ux%u", w, h) != 2 || *w == 0 || *h == 0) {
        std::fprintf(stderr, "error: --size %s: expected WxH\n", size.c_str());
        return false;
    }
    return true;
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

// The mini-engine's command line: renders a built-in scene, runs HBAO+ on it and writes the AO,
// the AO over a lit image and debug views as PNG.
#include <hbao/HBAO.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <glm/geometric.hpp>
#include <string>

#include "Core/PassPlan.h"
#include "PngWriter.h"
#include "Reference/Reference.h"
#include "SceneCatalog.h"

namespace {

using hbao::reference::Float4;
using hbao::reference::Image;

// A simple lit colour image: a warm key light and a cool sky fill from the world normals.
Image<Float4> ShadeLit(const hbao::scenes::RenderedScene& scene) {
    Image<Float4> lit(scene.worldNormals.width, scene.worldNormals.height);
    const glm::dvec3 light = glm::normalize(glm::dvec3(-0.4, 0.8, -0.5));
    for (uint32_t y = 0; y < lit.height; ++y) {
        for (uint32_t x = 0; x < lit.width; ++x) {
            if (!scene.hit.At(x, y)) {
                lit.At(x, y) = Float4{0.55f, 0.7f, 0.9f, 1.0f};
                continue;
            }
            const Float4& e = scene.worldNormals.At(x, y);
            const glm::dvec3 n(e.r * 2.0 - 1.0, e.g * 2.0 - 1.0, e.b * 2.0 - 1.0);
            const double key = std::max(0.0, glm::dot(n, light));
            const double sky = 0.5 + 0.5 * n.y;
            lit.At(x, y) = Float4{static_cast<float>(0.2 + 0.6 * key + 0.2 * sky),
                                  static_cast<float>(0.2 + 0.55 * key + 0.25 * sky),
                                  static_cast<float>(0.2 + 0.45 * key + 0.35 * sky), 1.0f};
        }
    }
    return lit;
}

Image<double> DepthView(const Image<double>& viewDepth) {
    double nearest = 1e30, farthest = 0.0;
    for (double z : viewDepth.texels) {
        if (hbao::reference::IsSky(z)) continue;
        nearest = std::min(nearest, z);
        farthest = std::max(farthest, z);
    }
    Image<double> out(viewDepth.width, viewDepth.height, 1, 1.0);
    for (size_t i = 0; i < out.texels.size(); ++i) {
        const double z = viewDepth.texels[i];
        if (!hbao::reference::IsSky(z))
            out.texels[i] = (z - nearest) / std::max(farthest - nearest, 1e-9);
    }
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"HBAO+ mini-engine: renders a built-in scene and runs HBAO+ on it"};
    std::string sceneName = "courtyard", outDir = "out", rhi = "reference";
    uint32_t width = 640, height = 360, cameraIndex = 0;
    bool listScenes = false;
    app.add_option("--scene", sceneName, "built-in scene (--list-scenes)");
    app.add_option("--camera", cameraIndex, "camera of the scene, from 0");
    app.add_option("--width", width, "image width")->check(CLI::Range(1u, 8192u));
    app.add_option("--height", height, "image height")->check(CLI::Range(1u, 8192u));
    app.add_option("--out", outDir, "folder for the PNG files");
    app.add_option("--rhi", rhi, "backend")->check(CLI::IsMember({"reference"}));
    app.add_flag("--list-scenes", listScenes, "list the built-in scenes");
    CLI11_PARSE(app, argc, argv);

    if (listScenes) {
        for (const auto& entry : hbao::mini::SceneCatalog())
            std::printf("%-10s %zu camera(s)  %s\n", entry.name.c_str(), entry.cameras.size(),
                        entry.description.c_str());
        return 0;
    }
    const hbao::mini::CatalogEntry* entry = hbao::mini::FindScene(sceneName);
    if (entry == nullptr) {
        std::fprintf(stderr, "error: --scene %s: no such scene (try --list-scenes)\n",
                     sceneName.c_str());
        return 2;
    }
    if (cameraIndex >= entry->cameras.size()) {
        std::fprintf(stderr, "error: --camera %u: scene %s has cameras 0..%zu\n", cameraIndex,
                     sceneName.c_str(), entry->cameras.size() - 1);
        return 2;
    }
    std::error_code ec;
    std::filesystem::create_directories(outDir, ec);
    if (ec) {
        std::fprintf(stderr, "error: --out %s: %s\n", outDir.c_str(), ec.message().c_str());
        return 2;
    }

    const auto& [eye, target] = entry->cameras[cameraIndex];
    const auto camera = hbao::scenes::LookAt(hbao::scenes::Convention::D3D, eye, target, 60.0,
                                             double(width) / height, 0.1, 200.0);
    const auto start = std::chrono::steady_clock::now();
    const hbao::scenes::RenderedScene scene =
        hbao::scenes::Render(entry->make(), camera, {width, height, 1, 0.0f, 1.0f});
    const std::chrono::duration<double, std::milli> renderTime =
        std::chrono::steady_clock::now() - start;

    hbao::reference::Inputs inputs;
    inputs.depth.projection = hbao::scenes::ToProjection(camera);
    inputs.depthTexture = &scene.hardwareDepth;
    inputs.secondDepthTexture = &scene.secondHardwareDepth;
    const hbao::Parameters parameters;
    std::printf("HBAO+ %u.%u.%u mini-engine: scene '%s' camera %u, %ux%u, backend %s\n",
                hbao::GetLibraryVersion().major, hbao::GetLibraryVersion().minor,
                hbao::GetLibraryVersion().patch, sceneName.c_str(), cameraIndex, width, height,
                rhi.c_str());
    std::printf("  scene ray-cast in %.1f ms\n", renderTime.count());

    // The AO alone, then the AO multiplied over the lit image, then the normals debug view.
    Image<Float4> aoTarget(width, height, 1, Float4{0, 0, 0, 1});
    hbao::reference::Intermediates passes;
    hbao::Result result =
        hbao::reference::Render(inputs, parameters, {hbao::OutputDesc{}, &aoTarget}, &passes);
    if (!result) {
        std::fprintf(stderr, "error: RenderAO: %s: %s\n", hbao::StatusName(result.status),
                     result.detail);
        return 1;
    }
    double total = 0.0;
    for (uint32_t i = 0; i < passes.timingCount; ++i) {
        std::printf("  %-20s %8.2f ms (CPU reference)\n",
                    hbao::core::PassName(passes.timings[i].kind), passes.timings[i].milliseconds);
        total += passes.timings[i].milliseconds;
    }
    std::printf("  %-20s %8.2f ms\n", "total", total);
    double mean = 0.0, darkest = 1.0;
    for (double v : passes.finalAO.texels) {
        mean += v;
        darkest = std::min(darkest, v);
    }
    std::printf("  AO mean %.3f, darkest %.3f\n",
                mean / static_cast<double>(passes.finalAO.texels.size()), darkest);

    Image<Float4> composite = ShadeLit(scene);
    const Image<Float4> lit = composite;
    hbao::OutputDesc multiply;
    multiply.blendMode = hbao::BlendMode::MultiplyRGB;
    hbao::reference::Intermediates unused;
    result = hbao::reference::Render(inputs, parameters, {multiply, &composite}, &unused);
    Image<Float4> normals(width, height);
    hbao::OutputDesc debug;
    debug.renderMask = hbao::RenderMask::DebugNormals;
    if (result) result = hbao::reference::Render(inputs, parameters, {debug, &normals}, &unused);
    if (!result) {
        std::fprintf(stderr, "error: RenderAO: %s: %s\n", hbao::StatusName(result.status),
                     result.detail);
        return 1;
    }

    const std::string dir = std::filesystem::path(outDir).string() + "/";
    bool ok = hbao::mini::WriteGrey(dir + "ao.png", passes.finalAO);
    ok = hbao::mini::WriteRgb(dir + "lit.png", lit) && ok;
    ok = hbao::mini::WriteRgb(dir + "ao_over_lit.png", composite) && ok;
    ok = hbao::mini::WriteRgb(dir + "normals.png", normals) && ok;
    ok = hbao::mini::WriteGrey(dir + "view_depth.png", DepthView(passes.viewDepth[0])) && ok;
    if (!ok) return 1;
    std::printf("wrote %sao.png, lit.png, ao_over_lit.png, normals.png, view_depth.png\n",
                dir.c_str());
    return 0;
}

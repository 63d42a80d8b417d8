// The main job without a window: N frames, then the last one read back and written as PNG.
#include <hbao/HBAO.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "CommandLine.h"
#include "GLMiniEngine.h"
#include "PngWriter.h"

namespace hbao::mini {

namespace {

// Linear view depth scaled to [0,1] over the visible range (nearest black, farthest white, sky
// white).
Image<double> ViewDepthImage(const Image<double>& depth, const ViewCamera& camera) {
    Image<double> z = LinearViewDepths(depth, camera);
    double nearest = 1e300, farthest = 0.0;
    for (double t : z.texels) {
        if (!std::isfinite(t)) continue;
        nearest = std::min(nearest, t);
        farthest = std::max(farthest, t);
    }
    for (double& t : z.texels)
        t = std::isfinite(t) ? (t - nearest) / std::max(farthest - nearest, 1e-9) : 1.0;
    return z;
}

void PrintProgress(uint32_t done, uint32_t total) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(kWidth * uint64_t{done} / total);
    std::fprintf(stderr, "\r  frame %u/%u [%.*s%.*s]", done, total, filled,
                 "##############################", kWidth - filled,
                 "..............................");
    if (done == total) std::fprintf(stderr, "\n");
    std::fflush(stderr);
}

double Median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

int RunHeadless(const MainOptions& o) {
    const std::string path = o.scene.empty() ? BundledScenePath() : o.scene;
    GltfScene scene;
    std::string error;
    if (!LoadScene(path, &scene, &error, MakeLoadOptions(o))) {
        std::fprintf(stderr, "error: --scene: %s\n", error.c_str());
        return 2;
    }
    if (o.listCameras) {
        PrintCameras(scene, o, double(o.width) / o.height);
        return 0;
    }
    ViewCamera camera;
    if (!ChooseCommandLineCamera(scene, o, double(o.width) / o.height, &camera, &error)) {
        std::fprintf(stderr, "error: %s\n", error.c_str());
        return 2;
    }
    std::error_code ec;
    std::filesystem::create_directories(o.outDir, ec);
    if (ec) {
        std::fprintf(stderr, "error: --out %s: %s\n", o.outDir.c_str(), ec.message().c_str());
        return 2;
    }

    const Version v = GetLibraryVersion();
    std::printf("HBAO+ %u.%u.%u mini-engine\n", v.major, v.minor, v.patch);
    const EngineOptions options = MakeEngineOptions(o, false, {});
    std::unique_ptr<FrameEngine> started;
    if (o.rhi == "gl") {
        started = std::make_unique<GLMiniEngine>(options);
    } else {
        started = std::make_unique<MiniEngine>(options);
    }
    FrameEngine& engine = *started;
    if (!RunExecCommands(engine, o.exec)) return 2;
    engine.LoadScene(scene);
    std::printf(
        "  device %s\n  scene %s: %zu triangles, %zu draws, %zu cameras\n"
        "  camera %s, %ux%u, %u frame(s), normals from the %s\n",
        engine.DeviceName().c_str(), path.c_str(), scene.TriangleCount(), scene.draws.size(),
        scene.cameras.size(), camera.name.c_str(), o.width, o.height, o.frames,
        o.normals == "gbuffer" ? "G-buffer" : "depth buffer");

    FrameRequest request;
    request.camera = camera;
    request.width = o.width;
    request.height = o.height;
    request.gbufferNormals = o.normals == "gbuffer";
    std::map<std::string, std::vector<double>> passTimes;
    std::vector<std::string> passOrder;
    std::vector<double> totals;
    FrameResult frame;
    for (uint32_t i = 0; i < o.frames; ++i) {
        const bool last = i + 1 == o.frames;
        request.debugNormals = last;
        request.readBack = last;
        frame = engine.RenderFrame(request);
        if (!frame.status) {
            // The projection is the camera's: name it, so that the user knows which to fix.
            const std::string which =
                frame.status.status == Status::InvalidProjectionMatrix
                    ? "camera \"" + camera.name + "\" (" + camera.source + "): "
                    : std::string();
            std::fprintf(stderr, "\nerror: frame %u: %s%s: %s\n", i, which.c_str(),
                         StatusName(frame.status.status), frame.status.detail);
            return 1;
        }
        if (frame.timings.valid) {
            for (uint32_t p = 0; p < frame.timings.count; ++p) {
                const std::string name = frame.timings.passes[p].pass;
                if (!passTimes.count(name)) passOrder.push_back(name);
                passTimes[name].push_back(frame.timings.passes[p].milliseconds);
            }
            totals.push_back(frame.timings.totalMilliseconds);
        }
        if (o.frames > 1) PrintProgress(i + 1, o.frames);
    }

    if (totals.empty()) {
        std::printf("  GPU timings: not available (no timestamps on this queue)\n");
    } else {
        std::printf("  GPU time per pass, median of %zu frame(s), the AO-over-lit view:\n",
                    totals.size());
        for (const std::string& name : passOrder)
            std::printf("    %-18s %8.3f ms\n", name.c_str(), Median(passTimes[name]));
        std::printf("    %-18s %8.3f ms\n", "total", Median(totals));
    }
    // Over the covered pixels: sky is 1 whatever the AO does, and would pull the mean to 1.
    double mean = 0.0, darkest = 1.0;
    size_t covered = 0;
    for (size_t i = 0; i < frame.images.ao.texels.size(); ++i) {
        if (!(frame.images.depth.texels[i] > 0.0)) continue;  // the cleared far plane: sky
        mean += frame.images.ao.texels[i];
        darkest = std::min(darkest, frame.images.ao.texels[i]);
        ++covered;
    }
    std::printf("  AO mean over the %zu covered pixels %.3f, darkest %.3f\n", covered,
                covered > 0 ? mean / double(covered) : 1.0, darkest);
    if (frame.coverage.valid) {
        std::printf(
            "  sky %.1f %% of the frame; %.1f %% of the covered pixels out of reach of "
            "the radius (AO 1)\n",
            100.0 * frame.coverage.SkyShare(), 100.0 * frame.coverage.OutOfReachShare());
    }

    const std::filesystem::path dir = std::filesystem::absolute(o.outDir);
    bool ok = WriteGrey((dir / "ao.png").string(), frame.images.ao);
    ok = WriteRgb((dir / "lit.png").string(), frame.images.lit) && ok;
    ok = WriteRgb((dir / "ao_over_lit.png").string(), frame.images.composite) && ok;
    ok = WriteRgb((dir / "normals.png").string(), frame.images.debugNormals) && ok;
    ok = WriteGrey((dir / "view_depth.png").string(), ViewDepthImage(frame.images.depth, camera)) &&
         ok;
    if (!ok) return 1;
    if (ReportValidationMessages(engine)) return 3;
    std::printf("wrote %s/{ao, ao_over_lit, lit, normals, view_depth}.png\n", dir.c_str());
    return 0;
}

}  // namespace hbao::mini

// hbao_ground_truth: the ray-traced ground truth of one view of a glTF scene, the converged HBAO+
// estimator on the depth buffer of the same view, and how far apart they are (README.md).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "CommandLine.h"
#include "ConvergedEstimator.h"
#include "GroundTruth.h"
#include "MiniEngine.h"
#include "MiniImageCopy.h"
#include "PngWriter.h"
#include "Reference/Reference.h"

namespace gt = hbao::groundtruth;
namespace mini = hbao::mini;
using hbao::reference::Image;

namespace {

double Since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

struct Difference {
    size_t pixels = 0;
    double rmse = 0.0, meanAbs = 0.0, maxAbs = 0.0, meanSigned = 0.0;
    double Psnr() const { return rmse > 0.0 ? -20.0 * std::log10(rmse) : INFINITY; }
};

// b - a over the pixels where mask (when given) is true.
template <typename A, typename B>
Difference Compare(const Image<A>& a, const Image<B>& b, const std::vector<bool>* mask = nullptr) {
    Difference d;
    double sum2 = 0.0, sumAbs = 0.0, sum = 0.0;
    for (size_t i = 0; i < a.texels.size(); ++i) {
        if (mask && !(*mask)[i]) continue;
        const double e = double(b.texels[i]) - double(a.texels[i]);
        sum2 += e * e;
        sumAbs += std::abs(e);
        sum += e;
        d.maxAbs = std::max(d.maxAbs, std::abs(e));
        ++d.pixels;
    }
    if (d.pixels) {
        const double n = static_cast<double>(d.pixels);
        d.rmse = std::sqrt(sum2 / n);
        d.meanAbs = sumAbs / n;
        d.meanSigned = sum / n;
    }
    return d;
}

void PrintDifference(const char* label, const Difference& d) {
    std::printf(
        "    %-22s RMSE %.5f (PSNR %.2f dB), mean |e| %.5f, max |e| %.4f, mean e %+.5f"
        " over %zu px\n",
        label, d.rmse, d.Psnr(), d.meanAbs, d.maxAbs, d.meanSigned, d.pixels);
}

Image<double> ToDouble(const Image<float>& image) {
    Image<double> out(image.width, image.height);
    for (size_t i = 0; i < image.texels.size(); ++i)
        out.texels[i] = image.texels[i];
    return out;
}

double NoiseBound(const gt::GroundTruthImage& image) {
    double sum = 0.0;
    for (float v : image.variance.texels)
        sum += v;
    return std::sqrt(sum / static_cast<double>(std::max<size_t>(image.variance.texels.size(), 1)));
}

std::vector<bool> GeometryMask(const gt::GroundTruthImage& image) {
    std::vector<bool> mask(image.viewDepth.texels.size());
    for (size_t i = 0; i < mask.size(); ++i)
        mask[i] = std::isfinite(image.viewDepth.texels[i]);
    return mask;
}

struct Options {
    std::string scene, camera;
    uint32_t width = 320, height = 180;
    double radius = 1.0;
    uint32_t rays = gt::kDefaultRaysPerPixel, seed = 0;
    unsigned threads = 0;
    std::string out = "ground-truth-out";
    std::string cache = gt::DefaultCacheDirectory();
    bool noCache = false;
    uint32_t directions = 64, steps = 32;
    std::string depth = "raster";
    std::string gpu;
    bool check = false;
    std::vector<uint32_t> noiseTable;
};

gt::GroundTruthImage TraceView(const Options& o, const gt::Triangles& triangles,
                               const mini::ViewCamera& camera, uint32_t rays, uint32_t seed,
                               bool quiet = false) {
    gt::TraceSettings settings;
    settings.radius = o.radius;
    settings.raysPerPixel = rays;
    settings.seed = seed;
    settings.threads = o.threads;
    settings.progress = gt::StderrProgressBar("tracing " + std::to_string(rays) + " rays/px");
    gt::CachedTraceInfo info;
    const std::string cache = o.noCache ? std::string() : o.cache;
    gt::GroundTruthImage image =
        gt::TraceWithCache(triangles, camera, o.width, o.height, settings, cache, &info);
    if (!quiet) {
        std::fflush(stderr);
        if (info.cacheHit) {
            std::printf("  ground truth: cache hit %s/%s (%.1f ms)\n", cache.c_str(),
                        gt::CacheFileName(gt::MakeCacheKey(gt::SceneHash(triangles), camera,
                                                           o.width, o.height, settings))
                            .c_str(),
                        info.traceMilliseconds);
        } else {
            std::printf("  ground truth: BVH %.1f ms, traced %llu rays in %.1f ms (%.2f Mrays/s)\n",
                        info.buildMilliseconds, static_cast<unsigned long long>(image.raysTraced),
                        info.traceMilliseconds,
                        static_cast<double>(image.raysTraced) / (info.traceMilliseconds * 1e3));
        }
    }
    return image;
}

int NoiseTable(const Options& o, const gt::Triangles& triangles, const mini::ViewCamera& camera) {
    std::printf("  noise of one estimate = RMSE(seed %u, seed %u) / sqrt(2); 1/255 = %.5f\n",
                o.seed, o.seed + 1, 1.0 / 255.0);
    std::printf(
        "  | rays/px | noise RMSE (image) | noise RMSE (geometry) | iid bound | ms/trace |\n"
        "  |---:|---:|---:|---:|---:|\n");
    for (uint32_t n : o.noiseTable) {
        const auto start = std::chrono::steady_clock::now();
        const gt::GroundTruthImage a = TraceView(o, triangles, camera, n, o.seed, true);
        const gt::GroundTruthImage b = TraceView(o, triangles, camera, n, o.seed + 1, true);
        const double ms = Since(start) / 2.0;
        const std::vector<bool> mask = GeometryMask(a);
        const double all = Compare(a.ao, b.ao).rmse / std::sqrt(2.0);
        const double geometry = Compare(a.ao, b.ao, &mask).rmse / std::sqrt(2.0);
        std::printf("  | %u | %.5f | %.5f | %.5f | %.0f |\n", n, all, geometry, NoiseBound(a), ms);
        std::fflush(stdout);
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    CLI::App app{
        "Ray-traced ground-truth ambient obscurance (Embree) of one view, and the "
        "converged HBAO+ estimator on the same view's depth buffer"};
    app.add_option("--scene", o.scene, "glTF scene (default: the bundled courtyard)");
    app.add_option("--camera", o.camera, "camera: index, name or auto (default 0)");
    app.add_option("--width", o.width, "image width")->check(CLI::Range(1u, 16384u));
    app.add_option("--height", o.height, "image height")->check(CLI::Range(1u, 16384u));
    app.add_option("--radius", o.radius, "AO radius in metres")->check(CLI::PositiveNumber);
    app.add_option("--rays", o.rays, "rays per pixel")->check(CLI::Range(1u, 1u << 24));
    app.add_option("--seed", o.seed, "sampling seed (another seed: an independent estimate)");
    app.add_option("--threads", o.threads, "worker threads (0: all cores)");
    app.add_option("--out", o.out, "output directory");
    app.add_option("--cache", o.cache, "ground-truth cache directory")->capture_default_str();
    app.add_flag("--no-cache", o.noCache, "neither read nor write the cache");
    app.add_option("--directions", o.directions, "converged estimator: directions")
        ->check(CLI::Range(1u, 4096u));
    app.add_option("--steps", o.steps, "converged estimator: steps per direction")
        ->check(CLI::Range(1u, 4096u));
    app.add_option("--depth", o.depth,
                   "depth buffer the estimator reads: raster (the mini-engine's D32, what HBAO+ "
                   "sees) or traced (the primary hits' view depths)")
        ->check(CLI::IsMember({"raster", "traced"}));
    app.add_option("--gpu", o.gpu, "Vulkan device name substring (raster depth)");
    app.add_flag("--check", o.check,
                 "trace a second, independent estimate and print the measured noise");
    app.add_option("--noise-table", o.noiseTable,
                   "only measure the noise for these ray counts (e.g. 64,256,1024,4096)")
        ->delimiter(',');
    CLI11_PARSE(app, argc, argv);

    const std::string path = o.scene.empty() ? mini::BundledScenePath() : o.scene;
    mini::GltfScene scene;
    std::string error;
    if (!mini::LoadScene(path, &scene, &error)) {
        std::fprintf(stderr, "error: --scene: %s\n", error.c_str());
        return 2;
    }
    mini::ViewCamera camera;
    if (!mini::ChooseCamera(scene, o.camera, double(o.width) / o.height, &camera, &error)) {
        std::fprintf(stderr, "error: %s\n", error.c_str());
        return 2;
    }
    const gt::Triangles triangles = gt::FromGltf(scene);
    std::printf("hbao_ground_truth: %s, %zu triangles, camera %s, %ux%u, R = %g m, %u rays/px\n",
                path.c_str(), triangles.TriangleCount(), camera.name.c_str(), o.width, o.height,
                o.radius, o.rays);
    std::fflush(stdout);
    if (!o.noiseTable.empty()) return NoiseTable(o, triangles, camera);

    std::error_code ec;
    std::filesystem::create_directories(o.out, ec);
    if (ec) {
        std::fprintf(stderr, "error: --out %s: %s\n", o.out.c_str(), ec.message().c_str());
        return 2;
    }

    const gt::GroundTruthImage truth = TraceView(o, triangles, camera, o.rays, o.seed);
    const std::vector<bool> geometry = GeometryMask(truth);

    // The depth buffer the estimator reads. The comparison that matters is on the rasterised
    // one: it is what HBAO+ sees (README.md).
    Image<float> depth;
    hbao::DepthDesc depthDesc;
    depthDesc.projection = camera.ForLibrary();
    if (o.depth == "raster") {
        const auto start = std::chrono::steady_clock::now();
        try {
            mini::MainOptions mainOptions;
            mainOptions.gpu = o.gpu;
            mini::EngineOptions engineOptions = mini::MakeEngineOptions(mainOptions, false, {});
            engineOptions.printInfo = false;
            mini::MiniEngine engine(engineOptions);
            engine.LoadScene(scene);
            mini::FrameRequest request;
            request.camera = camera;
            request.width = o.width;
            request.height = o.height;
            request.gbufferNormals = false;
            request.composite = false;
            request.readBack = true;
            const mini::FrameResult frame = engine.RenderFrame(request);
            if (!frame.status) {
                std::fprintf(stderr, "error: rendering the depth buffer: %s\n",
                             frame.status.detail);
                return 1;
            }
            depth = Image<float>(o.width, o.height);
            for (size_t i = 0; i < depth.texels.size(); ++i)
                depth.texels[i] = static_cast<float>(frame.images.depth.texels[i]);
            std::printf("  raster depth: %s, %.1f ms (start-up included)\n",
                        engine.Device().properties().deviceName, Since(start));
        } catch (const std::exception& e) {
            std::fprintf(stderr,
                         "error: the mini-engine could not render the depth (%s); "
                         "--depth traced needs no GPU\n",
                         e.what());
            return 1;
        }
        depthDesc.type = hbao::DepthType::HardwareDepths;
    } else {
        depth = truth.viewDepth;
        depthDesc.type = hbao::DepthType::ViewDepths;
    }

    gt::ConvergedSettings settings;
    settings.directions = o.directions;
    settings.steps = o.steps;
    settings.radius = static_cast<float>(o.radius);
    settings.threads = o.threads;
    gt::ConvergedInputs inputs;
    inputs.depth = depthDesc;
    inputs.depthTexture = &depth;
    auto start = std::chrono::steady_clock::now();
    const gt::ConvergedResult converged = gt::RunConvergedEstimator(inputs, settings);
    const double convergedMs = Since(start);
    if (!converged.result) {
        std::fprintf(stderr, "error: converged estimator: %s\n", converged.result.detail);
        return 1;
    }
    std::printf("  converged estimator: %u directions x %u steps on the %s depth, %.1f ms\n",
                o.directions, o.steps, o.depth.c_str(), convergedMs);

    if (o.depth == "raster") {
        // The primary hits against the rasteriser: same surfaces at the same pixel centres, so
        // apart from silhouette pixels they agree to float precision.
        size_t agree = 0, skyBoth = 0, differ = 0;
        for (size_t i = 0; i < geometry.size(); ++i) {
            const double traced = truth.viewDepth.texels[i];
            const double raster = converged.viewDepth.texels[i];
            const bool tracedSky = !std::isfinite(traced),
                       rasterSky = hbao::reference::IsSky(raster);
            if (tracedSky && rasterSky) {
                ++skyBoth;
            } else if (!tracedSky && !rasterSky && std::abs(raster - traced) <= 1e-3 * traced) {
                ++agree;
            } else {
                ++differ;
            }
        }
        std::printf(
            "  primary hits vs raster depth: %zu px agree within 1e-3 relative, %zu sky in "
            "both, %zu differ (%.2f %%, silhouettes)\n",
            agree, skyBoth, differ,
            100.0 * static_cast<double>(differ) / static_cast<double>(geometry.size()));
    }

    // Convergence checks: the ground truth's noise, the estimator's change from half the
    // directions and steps.
    std::printf("  convergence:\n    ground truth noise bound (independent rays) %.5f RMSE\n",
                NoiseBound(truth));
    if (o.check) {
        const gt::GroundTruthImage second = TraceView(o, triangles, camera, o.rays, o.seed + 1);
        std::printf("    ground truth noise, measured (two seeds) %.5f RMSE (1/255 = %.5f)\n",
                    Compare(truth.ao, second.ao).rmse / std::sqrt(2.0), 1.0 / 255.0);
    }
    gt::ConvergedSettings half = settings;
    half.directions = std::max(1u, settings.directions / 2);
    half.steps = std::max(1u, settings.steps / 2);
    const Image<double> halfAO =
        gt::ConvergedRawAO(converged.setup, converged.viewDepth, converged.normals, half);
    std::printf("    converged estimator %ux%u -> %ux%u changes by %.5f RMSE\n", half.directions,
                half.steps, settings.directions, settings.steps,
                Compare(halfAO, converged.rawAO).rmse);

    std::printf("  converged estimator - ground truth:\n");
    PrintDifference("all pixels", Compare(truth.ao, converged.ao));
    PrintDifference("geometry pixels", Compare(truth.ao, converged.ao, &geometry));

    const std::filesystem::path dir = std::filesystem::absolute(o.out);
    mini::Image<double> difference(o.width, o.height);
    for (size_t i = 0; i < difference.texels.size(); ++i)
        difference.texels[i] = 0.5 + 2.0 * (converged.ao.texels[i] - truth.ao.texels[i]);
    bool ok =
        mini::WriteGrey((dir / "ground_truth.png").string(), gt::ToMiniImage(ToDouble(truth.ao)));
    ok = mini::WriteGrey((dir / "converged.png").string(), gt::ToMiniImage(converged.ao)) && ok;
    ok = mini::WriteGrey((dir / "difference.png").string(), difference) && ok;
    if (!ok) return 1;
    std::printf(
        "wrote %s/{ground_truth, converged, difference}.png (difference: 0.5 + 2 x "
        "(converged - ground truth))\n",
        dir.c_str());
    return 0;
}

#include "AccuracyViews.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <glm/geometric.hpp>
#include <stdexcept>

#include "CommandLine.h"
#include "ProceduralMeshes.h"

namespace hbao::accuracy {

std::vector<View> TrainingViews() {
    return {
        {"courtyard", "overview", {1.0, 2.0}},
        {"courtyard", "figure", {0.5, 2.0}},
        {"assimp:glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb",
         "auto",
         {0.02, 0.05},
         true},
        {"procedural:spheres-by-a-wall", "front", {0.5, 1.0}},
        {"procedural:box-field", "above", {0.5, 1.0}},
    };
}

mini::GltfScene LoadViewScene(const std::string& scene) {
    if (scene == "procedural:spheres-by-a-wall") return SpheresByAWall();
    if (scene == "procedural:box-field") return BoxField();
    std::string path = scene == "courtyard" ? mini::BundledScenePath() : scene;
    if (path.rfind("assimp:", 0) == 0) path = "/usr/share/assimp/models/" + path.substr(7);
    mini::GltfScene s;
    std::string error;
    if (!mini::LoadScene(path, &s, &error)) throw std::runtime_error(error);
    return s;
}

std::string ViewTag(const View& view, double radius) {
    std::string tag = std::filesystem::path(view.scene).stem().string() + "-" + view.camera + "-r" +
                      std::to_string(radius).substr(0, 5);
    std::replace(tag.begin(), tag.end(), ':', '-');
    return tag;
}

void AddRunOptions(CLI::App& app, RunOptions* o) {
    app.add_option("--width", o->width)->check(CLI::Range(16u, 4096u));
    app.add_option("--height", o->height)->check(CLI::Range(16u, 4096u));
    app.add_option("--frames", o->frames, "GPU-timed frames per configuration (median)")
        ->check(CLI::Range(1u, 1000u));
    app.add_option("--rays", o->rays, "ground-truth rays per pixel");
    app.add_option("--cache", o->cache, "ground-truth cache folder");
    app.add_option("--gpu", o->gpu, "the Vulkan device whose name contains this");
}

std::unique_ptr<mini::MiniEngine> MakeEngine(const RunOptions& options) {
    mini::MainOptions main;
    main.gpu = options.gpu;
    mini::EngineOptions engineOptions = mini::MakeEngineOptions(main, false, {});
    engineOptions.printInfo = false;
    return std::make_unique<mini::MiniEngine>(engineOptions);
}

const mini::GltfScene& ViewWalker::Load(const std::string& scene) {
    if (scene != loaded_) {
        scene_ = LoadViewScene(scene);
        triangles_ = groundtruth::FromGltf(scene_);
        engine_.LoadScene(scene_);
        loaded_ = scene;
    }
    return scene_;
}

void ViewWalker::Walk(const std::vector<View>& views,
                      const std::function<void(PreparedView&)>& visit) {
    const uint32_t width = options_.width, height = options_.height;
    for (const View& view : views) {
        const mini::GltfScene& scene = Load(view.scene);
        mini::ViewCamera camera;
        std::string error;
        if (!mini::ChooseCamera(scene, view.camera, double(width) / height, &camera, &error))
            throw std::runtime_error(error);
        const double diagonal = glm::length(scene.boundsMax - scene.boundsMin);
        for (double r : view.radii) {
            PreparedView v;
            v.view = &view;
            v.radius = view.radiiRelative ? r * diagonal : r;
            v.tag = ViewTag(view, v.radius);
            v.camera = camera;
            std::printf("%s: ground truth...\n", v.tag.c_str());
            std::fflush(stdout);
            groundtruth::TraceSettings trace;
            trace.radius = v.radius;
            trace.raysPerPixel = options_.rays;
            trace.progress = groundtruth::StderrProgressBar(v.tag);
            groundtruth::CachedTraceInfo info;
            const groundtruth::GroundTruthImage truth = groundtruth::TraceWithCache(
                triangles_, camera, width, height, trace, options_.cache, &info);
            v.truth = Image<double>(width, height);
            for (size_t i = 0; i < v.truth.texels.size(); ++i)
                v.truth.texels[i] = truth.ao.texels[i];
            const PluginFrame base =
                RenderWithPlugin(engine_, camera, width, height,
                                 {{"r.HBAO.Radius", std::to_string(v.radius)}}, 1, false);
            v.covered = Image<uint8_t>(width, height, 1, 0);
            v.depth = reference::Image<float>(width, height);
            for (size_t i = 0; i < v.covered.texels.size(); ++i) {
                v.covered.texels[i] = base.images.depth.texels[i] > 0.0;
                v.depth.texels[i] = static_cast<float>(base.images.depth.texels[i]);
            }
            visit(v);
        }
    }
}

}  // namespace hbao::accuracy

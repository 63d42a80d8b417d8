// The views the accuracy figures are measured on, shared by the time-against-error benchmark and
// the calibration: a scene ("courtyard", "assimp:<path under /usr/share/assimp/models>",
// "procedural:<name>" or a file path), a camera choice of the mini-engine and radii in metres or,
// relative, as fractions of the scene's bounding-box diagonal.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "AccuracyTools.h"
#include "GltfScene.h"
#include "GroundTruth.h"
#include "Reference/Image.h"

namespace hbao::accuracy {

struct View {
    std::string scene, camera;
    std::vector<double> radii;
    bool radiiRelative = false;
};

// The training views: the courtyard's overview and figure cameras, assimp's 2CylinderEngine and
// two procedural scenes, two radii each.
std::vector<View> TrainingViews();

// Loads a view's scene (throws std::runtime_error naming the file on failure).
mini::GltfScene LoadViewScene(const std::string& scene);

// A file name for one view at one radius: "<scene stem>-<camera>-r<radius>".
std::string ViewTag(const View& view, double radius);

// The command line the accuracy programs share, and the quiet mini-engine they run on.
struct RunOptions {
    uint32_t width = 320, height = 180, frames = 5, rays = groundtruth::kDefaultRaysPerPixel;
    std::string cache = groundtruth::DefaultCacheDirectory(), gpu;
};
void AddRunOptions(CLI::App& app, RunOptions* options);
std::unique_ptr<mini::MiniEngine> MakeEngine(const RunOptions& options);

// One view at one radius, ready to measure: its ground truth (cached), the depth buffer the
// mini-engine rasterised (as the CPU reference and the converged estimator read it) and the mask
// of covered pixels.
struct PreparedView {
    const View* view = nullptr;
    std::string tag;
    double radius = 0.0;  // metres
    mini::ViewCamera camera;
    Image<double> truth;
    Image<uint8_t> covered;
    reference::Image<float> depth;
};

// Loads each view's scene into the engine (once for consecutive views of one scene), then for
// each radius traces its ground truth and renders its depth, and calls visit.
class ViewWalker {
public:
    ViewWalker(mini::MiniEngine& engine, const RunOptions& options)
        : engine_(engine), options_(options) {}
    void Walk(const std::vector<View>& views, const std::function<void(PreparedView&)>& visit);
    // The view's scene in the engine again, where another was loaded since.
    const mini::GltfScene& Load(const std::string& scene);

private:
    mini::MiniEngine& engine_;
    const RunOptions& options_;
    std::string loaded_;
    mini::GltfScene scene_;
    groundtruth::Triangles triangles_;
};

}  // namespace hbao::accuracy

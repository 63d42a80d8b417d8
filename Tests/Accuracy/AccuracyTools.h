// What the accuracy tests and the time-against-error benchmark share: a view rendered through the
// plugin with given console variables, classic HBAO run on the same depth buffer, error metrics
// over an optional mask, the halo region of a dual-layer scene and the temporal flicker metric.
#pragma once

#include <hbao/HBAO.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "Image.h"
#include "MiniEngine.h"
#include "ViewCamera.h"

namespace hbao::accuracy {

// The mini-engine's image type: the frames it reads back come in it.
using mini::Image;
using CvarList = std::vector<std::pair<std::string, std::string>>;

struct ErrorStats {
    double rmse = 0.0, psnr = 0.0, meanAbs = 0.0, maxAbs = 0.0;  // PSNR with peak 1
    size_t pixels = 0;
};
// Over the pixels where mask is non-zero (every pixel without a mask).
ErrorStats Compare(const Image<double>& actual, const Image<double>& expected,
                   const Image<uint8_t>* mask = nullptr);

// The console back to its defaults, then `cvars` (throws std::runtime_error on a refusal).
void ApplyCvars(mini::MiniEngine& engine, const CvarList& cvars);

struct PluginFrame {
    mini::FrameImages images;
    PassTimings timings;         // the last frame's
    double medianTotalMs = 0.0;  // over the frames rendered
};
// Renders `frames` frames of the view with HBAO+ through the plugin (the AO view only) and reads
// the last one back. gbufferNormals off: HBAO+ rebuilds the normals from depth.
PluginFrame RenderWithPlugin(mini::MiniEngine& engine, const mini::ViewCamera& camera,
                             uint32_t width, uint32_t height, const CvarList& cvars,
                             uint32_t frames = 1, bool gbufferNormals = true);

// Classic HBAO (Tests/Benchmarks/ClassicHBAO.comp) on the mini-engine's depth buffer.
class ClassicHBAO {
public:
    explicit ClassicHBAO(mini::MiniEngine& engine);
    ~ClassicHBAO();
    ClassicHBAO(const ClassicHBAO&) = delete;
    ClassicHBAO& operator=(const ClassicHBAO&) = delete;
    // The scene drawn, then `runs` dispatches of classic HBAO with these parameters (radius,
    // bias, power exponent, step count, scales are read); the AO read back.
    Image<double> Render(const mini::ViewCamera& camera, uint32_t width, uint32_t height,
                         const Parameters& parameters, uint32_t runs = 1,
                         double* medianMs = nullptr);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The halo region of a view with a dynamic object: background pixels (the first and second
// layers hold the same surface) within the projected AO radius of a pixel where the dynamic
// object hides static geometry (the second layer) that lies within the AO radius of the
// background point in view space and above its tangent plane, with HBAO+'s term (cosine times
// falloff) of at least 0.1 (so it would occlude it visibly). Those pixels
// have occluders the first layer cannot show: one layer misses their occlusion, the second layer
// gives it back. Perspective cameras only.
Image<uint8_t> HaloRegion(const mini::FrameImages& frame, const mini::ViewCamera& camera,
                          double radiusMeters);

// The flicker metric: for every static surface point seen in the first frame (away from depth
// edges), its AO in every frame after reprojection (bilinear, and kept only when the reprojected
// depth agrees within 1 %), its temporal standard deviation; the mean over points seen in all
// frames.
struct FlickerFrame {
    mini::ViewCamera camera;
    Image<double> depth;  // hardware depth, reversed-Z
    Image<double> ao;
};
struct Flicker {
    double meanTemporalStdDev = 0.0;
    size_t points = 0;
};
Flicker MeasureFlicker(const std::vector<FlickerFrame>& frames);

}  // namespace hbao::accuracy

#include "AccuracyTools.h"

#include <hbao_plugin/ConsoleCommands.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_inverse.hpp>
#include <limits>
#include <stdexcept>

#include "ClassicHBAO.h"
#include "ComputeBaseline.h"
#include "Core/FrameConstants.h"
#include "Core/FrameSetup.h"

namespace hbao::accuracy {

ErrorStats Compare(const Image<double>& actual, const Image<double>& expected,
                   const Image<uint8_t>* mask) {
    if (actual.width != expected.width || actual.height != expected.height)
        throw std::runtime_error("Compare: the images differ in size");
    ErrorStats s;
    double squares = 0.0, sum = 0.0;
    for (size_t i = 0; i < actual.texels.size(); ++i) {
        if (mask != nullptr && mask->texels[i] == 0) continue;
        const double e = std::abs(actual.texels[i] - expected.texels[i]);
        squares += e * e;
        sum += e;
        s.maxAbs = std::max(s.maxAbs, e);
        ++s.pixels;
    }
    if (s.pixels == 0) return s;
    s.rmse = std::sqrt(squares / double(s.pixels));
    s.meanAbs = sum / double(s.pixels);
    s.psnr =
        s.rmse > 0.0 ? 20.0 * std::log10(1.0 / s.rmse) : std::numeric_limits<double>::infinity();
    return s;
}

void ApplyCvars(mini::MiniEngine& engine, const CvarList& cvars) {
    plugin::ConsoleRegistry& console = engine.Plugin().Console();
    console.ResetToDefaults();
    for (const auto& [name, value] : cvars) {
        const plugin::CommandResult r =
            plugin::ExecuteCommand(console, name + " " + value, plugin::SetBy::Console);
        if (!r.ok) throw std::runtime_error(name + " " + value + ": " + r.output);
    }
}

PluginFrame RenderWithPlugin(mini::MiniEngine& engine, const mini::ViewCamera& camera,
                             uint32_t width, uint32_t height, const CvarList& cvars,
                             uint32_t frames, bool gbufferNormals) {
    ApplyCvars(engine, cvars);
    mini::FrameRequest request;
    request.camera = camera;
    request.width = width;
    request.height = height;
    request.composite = false;
    request.gbufferNormals = gbufferNormals;
    std::vector<double> totals;
    PluginFrame out;
    for (uint32_t f = 0; f < frames; ++f) {
        request.readBack = f + 1 == frames;
        mini::FrameResult r = engine.RenderFrame(request);
        if (!r.status) throw std::runtime_error(std::string("RenderFrame: ") + r.status.detail);
        if (r.timings.valid) totals.push_back(r.timings.totalMilliseconds);
        out.timings = r.timings;
        if (request.readBack) out.images = std::move(r.images);
    }
    std::sort(totals.begin(), totals.end());
    out.medianTotalMs = totals.empty() ? 0.0 : totals[totals.size() / 2];
    return out;
}

struct ClassicHBAO::Impl {
    mini::MiniEngine& engine;
    bench::ComputeBaseline pipeline;
    mini::GpuBuffer constants;
    Impl(mini::MiniEngine& e)
        : engine(e),
          pipeline(e.Device().device(), e.Device().physicalDevice(), kSpirv_ClassicHBAO,
                   sizeof(kSpirv_ClassicHBAO), HBAO_GROUP_SIZE, HBAO_GROUP_SIZE) {
        constants = e.Device().CreateHostBuffer(sizeof(shader::HBAOFrameConstants),
                                                VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    }
    ~Impl() { engine.Device().Destroy(constants); }
};

ClassicHBAO::ClassicHBAO(mini::MiniEngine& engine) : impl_(std::make_unique<Impl>(engine)) {}
ClassicHBAO::~ClassicHBAO() = default;

Image<double> ClassicHBAO::Render(const mini::ViewCamera& camera, uint32_t width, uint32_t height,
                                  const Parameters& parameters, uint32_t runs, double* medianMs) {
    mini::MiniEngine& engine = impl_->engine;
    mini::SceneRenderer* renderer = engine.Renderer();
    if (renderer == nullptr) throw std::runtime_error("ClassicHBAO: no scene loaded");
    renderer->Resize(width, height);
    // The same constants HBAO+ would use for this view (the classic shader reads what it needs).
    core::FrameDesc frame;
    frame.depth.projection = camera.ForLibrary();
    frame.depthTexture = frame.outputTexture = {width, height, 1};
    core::FrameSetup setup;
    if (const Result r = core::PrepareFrame(frame, parameters, &setup); !r)
        throw std::runtime_error(std::string("ClassicHBAO: ") + r.detail);
    core::BuildFrameConstants(setup, frame.output,
                              static_cast<shader::HBAOFrameConstants*>(impl_->constants.mapped));
    mini::RenderDevice& device = engine.Device();
    VkCommandBuffer cb = device.BeginCommands();
    renderer->RecordScene(cb, camera);
    const mini::FrameTargets& t = renderer->targets();
    impl_->pipeline.Record(cb, impl_->constants.buffer, sizeof(shader::HBAOFrameConstants),
                           t.depth.view, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL, t.ao.view,
                           width, height, std::max(runs, 1u));
    renderer->RecordReadback(cb);
    device.SubmitAndWait(cb);
    if (medianMs != nullptr) {
        std::vector<double> ms = impl_->pipeline.Milliseconds();
        std::sort(ms.begin(), ms.end());
        *medianMs = ms.empty() ? 0.0 : ms[ms.size() / 2];
    }
    return renderer->ReadBack().ao;
}

Image<uint8_t> HaloRegion(const mini::FrameImages& frame, const mini::ViewCamera& camera,
                          double radiusMeters) {
    // A hidden point counts as an occluder when HBAO+'s own term for it, cosine above the tangent
    // plane times the falloff 1 - d^2/R^2, is at least 0.1. One sample of weight 2/(8 StepCount)
    // (a first step at StepCount 4) with a smaller term changes the AO by under 2/255, so a hidden
    // point that weak cannot make a halo; counting it would fill the region with crease pixels
    // whose error both layers share. (The cosine alone, > 0.1, counted hidden points at the very
    // edge of the radius: at 640x360 that region was half again as large and its RMSE fell 24 %.)
    constexpr double kOccludingTerm = 0.1;
    const uint32_t w = frame.depth.width, h = frame.depth.height;
    const glm::dmat4 clipToView = glm::inverse(camera.projection);
    const auto viewPosition = [&](const Image<double>& depth, uint32_t x, uint32_t y) {
        const glm::dvec4 v =
            clipToView *
            glm::dvec4(2.0 * (x + 0.5) / w - 1.0, 2.0 * (y + 0.5) / h - 1.0, depth.At(x, y), 1.0);
        return glm::dvec3(v) / v.w;
    };
    const Image<double> z1 = mini::LinearViewDepths(frame.depth, camera);
    const Image<double> z2 = mini::LinearViewDepths(frame.secondDepth, camera);
    const auto inFront = [&](uint32_t x, uint32_t y) {
        const double a = z1.At(x, y), b = z2.At(x, y);
        return std::isfinite(a) && std::isfinite(b) && a < b * 0.999;
    };
    const double radiusToScreen = radiusMeters * 0.5 * h * std::abs(camera.projection[1][1]);
    Image<uint8_t> region(w, h, 1, 0);
    for (uint32_t y = 0; y < h; ++y) {
        for (uint32_t x = 0; x < w; ++x) {
            const double z = z1.At(x, y);
            const bool background = std::isfinite(z) && std::isfinite(z2.At(x, y)) &&
                                    std::abs(z - z2.At(x, y)) <= 1e-4 * z;
            if (!background) continue;
            const glm::dvec3 p = viewPosition(frame.depth, x, y);
            // The surface normal from the neighbours (towards the camera).
            if (x == 0 || y == 0 || x + 1 == w || y + 1 == h) continue;
            glm::dvec3 n = glm::cross(
                viewPosition(frame.depth, x + 1, y) - viewPosition(frame.depth, x - 1, y),
                viewPosition(frame.depth, x, y + 1) - viewPosition(frame.depth, x, y - 1));
            if (glm::length(n) == 0.0) continue;
            n = glm::normalize(n);
            if (glm::dot(n, p) > 0.0) n = -n;
            const int r = static_cast<int>(std::ceil(radiusToScreen / z));
            bool hidden = false;
            for (int dy = -r; dy <= r && !hidden; ++dy) {
                for (int dx = -r; dx <= r && !hidden; ++dx) {
                    const int qx = int(x) + dx, qy = int(y) + dy;
                    if (qx < 0 || qy < 0 || qx >= int(w) || qy >= int(h) ||
                        dx * dx + dy * dy > r * r || !inFront(uint32_t(qx), uint32_t(qy)))
                        continue;
                    const glm::dvec3 behind =
                        viewPosition(frame.secondDepth, uint32_t(qx), uint32_t(qy));
                    const glm::dvec3 v = behind - p;
                    const double d = glm::length(v);
                    // Hidden, within the radius, and above the surface: it would occlude.
                    const double falloff = 1.0 - (d * d) / (radiusMeters * radiusMeters);
                    hidden =
                        d > 0.0 && falloff > 0.0 && glm::dot(n, v) / d * falloff >= kOccludingTerm;
                }
            }
            region.At(x, y) = hidden;
        }
    }
    return region;
}

namespace {

double Bilinear(const Image<double>& image, double x, double y) {
    const double fx = x - 0.5, fy = y - 0.5;
    const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
    const double ax = fx - x0, ay = fy - y0;
    const auto at = [&](int xi, int yi) {
        xi = std::clamp(xi, 0, int(image.width) - 1);
        yi = std::clamp(yi, 0, int(image.height) - 1);
        return image.At(uint32_t(xi), uint32_t(yi));
    };
    return (1 - ay) * ((1 - ax) * at(x0, y0) + ax * at(x0 + 1, y0)) +
           ay * ((1 - ax) * at(x0, y0 + 1) + ax * at(x0 + 1, y0 + 1));
}

}  // namespace

Flicker MeasureFlicker(const std::vector<FlickerFrame>& frames) {
    Flicker result;
    if (frames.empty()) return result;
    const FlickerFrame& first = frames[0];
    const uint32_t w = first.depth.width, h = first.depth.height;
    const Image<double> z0 = mini::LinearViewDepths(first.depth, first.camera);
    std::vector<Image<double>> depths;
    for (const FlickerFrame& f : frames)
        depths.push_back(mini::LinearViewDepths(f.depth, f.camera));
    const glm::dmat4 clipToWorld0 = glm::inverse(first.camera.projection * first.camera.view);
    double sum = 0.0;
    for (uint32_t y = 1; y + 1 < h; ++y) {
        for (uint32_t x = 1; x + 1 < w; ++x) {
            // Static surface away from depth edges: the 3x3 neighbourhood is one smooth surface.
            const double z = z0.At(x, y);
            if (!std::isfinite(z)) continue;
            bool edge = false;
            for (int dy = -1; dy <= 1 && !edge; ++dy)
                for (int dx = -1; dx <= 1 && !edge; ++dx) {
                    const double n = z0.At(x + dx, y + dy);
                    edge = !std::isfinite(n) || std::abs(n - z) > 0.02 * z;
                }
            if (edge) continue;
            const glm::dvec4 ndc(2.0 * (x + 0.5) / w - 1.0, 2.0 * (y + 0.5) / h - 1.0,
                                 first.depth.At(x, y), 1.0);
            glm::dvec4 world = clipToWorld0 * ndc;
            world /= world.w;
            double mean = 0.0, squares = 0.0;
            size_t seen = 0;
            for (size_t k = 0; k < frames.size(); ++k) {
                const glm::dvec4 clip = frames[k].camera.projection * frames[k].camera.view * world;
                const double sx = (clip.x / clip.w + 1.0) * 0.5 * w;
                const double sy = (clip.y / clip.w + 1.0) * 0.5 * h;
                if (sx < 1.0 || sy < 1.0 || sx > w - 1.0 || sy > h - 1.0) break;
                const double expected = -(frames[k].camera.view * world).z;
                const double found = Bilinear(depths[k], sx, sy);
                if (!std::isfinite(found) || std::abs(found - expected) > 0.01 * expected) break;
                const double ao = Bilinear(frames[k].ao, sx, sy);
                mean += ao;
                squares += ao * ao;
                ++seen;
            }
            if (seen != frames.size()) continue;
            mean /= double(seen);
            sum += std::sqrt(std::max(0.0, squares / double(seen) - mean * mean));
            ++result.points;
        }
    }
    result.meanTemporalStdDev = result.points ? sum / double(result.points) : 0.0;
    return result;
}

}  // namespace hbao::accuracy

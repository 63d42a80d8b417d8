// Ray-traced ground truth for HBAO+ (reference 3 of ../shared/DESIGN.md "Accuracy: three
// references"): the ambient obscurance of the real scene geometry, traced with Embree from the
// camera's own primary hits.
//
// What is computed, per pixel:
// - the camera's primary ray through the pixel centre (perspective or orthographic), obtained by
//   inverting the camera's view-projection: Vulkan clip space, reversed-Z (the near plane is
//   NDC z = 1, the far plane or infinity NDC z = 0) and NDC y = -1 on the first row, so row 0 is
//   the top of the image. The ray starts on the near plane and ends on the far plane, so what
//   the rasteriser clips away is not hit either;
// - its nearest hit point p (rebuilt in double from the hit triangle and its barycentrics, so it
//   lies on the triangle's plane) and the triangle's geometric normal n, turned towards the
//   camera (scenes are rendered without culling, so either side of a triangle can be seen);
// - N cosine-weighted directions w over the hemisphere around n, each traced from p to
//   tfar = R (the AO radius in metres); a hit at distance d contributes f(d) = 1 - d^2 / R^2 (the
//   falloff HBAO+ applies per sample), a miss contributes 0;
// - AO = 1 - (1/N) sum f(d_i). Pixels whose primary ray hits nothing (sky) get AO = 1.
//
// Why this is the quantity HBAO+ approximates (with Bias = 0 and PowerExponent = 1):
// the expectation of the estimator above is the cosine-weighted ambient obscurance
//     AO = 1 - (1/pi) * integral over the hemisphere of cos(theta) f(d(w)) dw,
// with theta the angle between n and w and d(w) the distance to the first surface along w.
// HBAO+'s per-sample term is saturate(dot(N, V) / |V| - Bias) * saturate(1 - |V|^2 / R^2), with
// V the vector to a point S of the depth buffer: with Bias = 0 that is cos(theta) * f(|V|) for
// the direction towards S, and HBAO+ averages it over directions and distances around the
// pixel. Here the directions are drawn with density cos(theta) / pi, so the cosine is carried
// by the sampling and each ray contributes f(d) alone: the same integrand, integrated over the
// true hemisphere and the true nearest surface instead of the depth buffer's points. What is
// left between the two is exactly HBAO+'s approximation: it sees only the depth buffer's first
// layer (a height field, nothing behind or off screen), it samples points of surfaces rather
// than the first hit of each direction, it normalises with 1 - 2 * mean term, and Bias and
// PowerExponent != 1 reshape the result on purpose. The comparison measures those.
//
// Sampling: per pixel, the first N points of the two-dimensional Sobol' sequence (van der Corput
// and the second Sobol' dimension), randomised by a digital shift (an XOR with two 32-bit values
// hashed from the seed and the pixel coordinates), mapped to the disk with Shirley and Chiu's
// concentric map and lifted to the hemisphere (Malley's method: uniform on the disk is cosine-
// weighted on the hemisphere). The shifted points are uniform (the estimate is unbiased) and
// stratified (any power-of-two prefix is a (0,m,2)-net). The result depends only on the inputs
// and the seed: bit for bit the same for any thread count; another seed gives an independent
// estimate (how the noise is measured: README.md).
//
// Ray offset: each AO ray starts at p + eps * n with eps = 2^-16 * max(|p|_inf, longest edge of
// the hit triangle). Embree works in float: the origin converted to float moves by up to
// 2^-24 * |p|_inf per axis, and its triangle test, which subtracts the ray origin from the
// vertices in float, errs by a small multiple of 2^-24 times the coordinates involved (of the
// order of the triangle's extent). An offset of 2^8 = 256 times that unit clears both with a wide
// margin, on a scene of any scale (a fixed epsilon would be too small for a kilometre-sized
// scene and too large for a millimetre-sized one). Its cost is a bias of order eps / R (surfaces
// within eps of p are missed): for the courtyard (coordinates and triangles up to ~40 m)
// eps <= 6e-4 m, under 1/1000 of AO for R = 1 m.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "GltfScene.h"
#include "Reference/Image.h"
#include "ViewCamera.h"

namespace hbao::groundtruth {

// The default number of rays per pixel, from the noise measured on the courtyard's overview and
// figure views at R = 1 and 2 m (README.md): 256 already keeps the noise under 1/255 RMSE, but
// with a 1.5x margin at R = 2 m, and it grows with R; 1024 is the smallest power of four that
// stays 4x under it on every view measured (at most 0.00094) and still under it at R = 4 m.
inline constexpr uint32_t kDefaultRaysPerPixel = 1024;

// World-space triangles: 3 indices per triangle into positions.
struct Triangles {
    std::vector<glm::vec3> positions;
    std::vector<uint32_t> indices;
    size_t TriangleCount() const { return indices.size() / 3; }
};
Triangles FromGltf(const mini::GltfScene& scene);

// A 64-bit FNV-1a hash of what is traced: the vertex and index counts, every position (float
// bits) and every index. It identifies the scene in the cache key; two files that flatten to the
// same triangles (a .gltf and its .glb, say) share their cache entries, and any change of a
// .bin, a node transform or an index changes it.
uint64_t SceneHash(const Triangles& triangles);

// The primary ray of pixel (x, y) of a width x height image: from the near plane (origin) along
// the unit direction, for t in [0, tMax] (tMax is the far plane, +infinity when it is infinite).
struct PrimaryRay {
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0.0, 0.0, -1.0};
    double tMax = 0.0;
};
PrimaryRay PixelRay(const mini::ViewCamera& camera, uint32_t width, uint32_t height, uint32_t x,
                    uint32_t y);

struct TraceSettings {
    double radius = 1.0;  // metres (world units)
    uint32_t raysPerPixel = kDefaultRaysPerPixel;
    uint32_t seed = 0;     // another seed gives an independent estimate
    unsigned threads = 0;  // 0: std::thread::hardware_concurrency(); never changes the result
    // Called on the calling thread, about every 0.1 s and once at the end, with the rows done.
    std::function<void(uint32_t rowsDone, uint32_t rowsTotal)> progress;
};

struct GroundTruthImage {
    reference::Image<float> ao;         // 1 - mean contribution; 1 over the sky
    reference::Image<float> viewDepth;  // primary hit's view depth (positive); +inf over the sky
    // The sample variance of the contributions divided by the ray count: the squared standard
    // error the estimate would have with independent rays. The stratified rays do better, so
    // sqrt(mean) over the image is an upper bound of the noise (README.md has the measured one).
    reference::Image<float> variance;
    uint32_t raysPerPixel = 0;
    uint64_t raysTraced = 0;  // primary and AO rays
};

// The Embree device and the scene's BVH, built once, traced for any number of views. Tracing is
// const and thread-safe. Throws std::runtime_error with Embree's message on failure.
class Tracer {
public:
    explicit Tracer(const Triangles& triangles);
    ~Tracer();
    Tracer(const Tracer&) = delete;
    Tracer& operator=(const Tracer&) = delete;

    GroundTruthImage Trace(const mini::ViewCamera& camera, uint32_t width, uint32_t height,
                           const TraceSettings& settings) const;
    double BuildMilliseconds() const { return buildMilliseconds_; }

private:
    struct Embree;
    std::unique_ptr<Embree> embree_;
    std::vector<glm::vec3> positions_;
    std::vector<uint32_t> indices_;
    double buildMilliseconds_ = 0.0;
};

// The disk cache. An entry is keyed by everything the result depends on:
//   kCacheFormatVersion (bumped whenever the tracer would give another image for the same key:
//   sampler, offset rule, file layout), SceneHash, the view and projection matrices (32 doubles,
//   bit for bit), the orthographic flag, width, height, radius (double bits), rays per pixel
//   and seed.
// The file is <dir>/gt-<16 hex digits of the key's hash>.bin: a magic, the full key (compared
// field by field on load, so a hash collision is a miss), the three float images, and an FNV-1a
// checksum of all of it (a truncated or corrupt file is a miss and is rewritten). Files are
// written to a temporary name and renamed, so concurrent writers never leave a torn entry.
inline constexpr uint32_t kCacheFormatVersion = 1;

struct CacheKey {
    uint32_t formatVersion = kCacheFormatVersion;
    uint64_t sceneHash = 0;
    double view[16] = {}, projection[16] = {};  // column-major, as glm stores them
    uint32_t orthographic = 0;
    uint32_t width = 0, height = 0;
    double radius = 0.0;
    uint32_t raysPerPixel = 0;
    uint32_t seed = 0;
};
CacheKey MakeCacheKey(uint64_t sceneHash, const mini::ViewCamera& camera, uint32_t width,
                      uint32_t height, const TraceSettings& settings);
std::string CacheFileName(const CacheKey& key);  // "gt-<hex>.bin"

// ${build}/ground-truth-cache (the build tree this was compiled in).
std::string DefaultCacheDirectory();

// Returns false (a miss) when there is no valid entry for the key.
bool LoadFromCache(const std::string& directory, const CacheKey& key, GroundTruthImage* image);
// Creates the directory when needed; returns false (and says why on stderr) on failure.
bool StoreInCache(const std::string& directory, const CacheKey& key, const GroundTruthImage& image);

struct CachedTraceInfo {
    bool cacheHit = false;
    double buildMilliseconds = 0.0;  // BVH build (0 on a hit)
    double traceMilliseconds = 0.0;  // tracing, or loading the entry on a hit
};

// The cache in front of a tracer: looks the key up under cacheDirectory (empty: no cache), and
// on a miss builds the BVH, traces and stores the entry. A hit returns the image a miss stored,
// bit for bit, without building or tracing anything.
GroundTruthImage TraceWithCache(const Triangles& triangles, const mini::ViewCamera& camera,
                                uint32_t width, uint32_t height, const TraceSettings& settings,
                                const std::string& cacheDirectory, CachedTraceInfo* info = nullptr);

// A progress callback that draws "  label [#####.....] 42%" on stderr.
std::function<void(uint32_t, uint32_t)> StderrProgressBar(std::string label);

}  // namespace hbao::groundtruth

// The ray-traced ground truth: primary rays, no self-occlusion, the crease's closed form,
// determinism, the cache, and the comparison with the converged estimator on the courtyard.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>

#include "ConvergedEstimator.h"
#include "GroundTruth.h"

namespace hbao::groundtruth {
namespace {

void AddQuad(Triangles* t, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
             const glm::dvec3& d) {
    const auto base = static_cast<uint32_t>(t->positions.size());
    for (const glm::dvec3& p : {a, b, c, d})
        t->positions.emplace_back(p);
    for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u})
        t->indices.push_back(base + i);
}

// The plane y = 0 over [-size, size]^2, as two triangles, moved by transform.
Triangles Plane(double size, const glm::dmat4& transform = glm::dmat4(1.0)) {
    Triangles t;
    const auto at = [&](double x, double z) {
        return glm::dvec3(transform * glm::dvec4(x, 0.0, z, 1.0));
    };
    AddQuad(&t, at(-size, -size), at(size, -size), at(size, size), at(-size, size));
    return t;
}

// A floor (y = 0, x <= 0) and a wall (x = 0, y >= 0) meeting at a right angle along z.
Triangles Crease(double size) {
    Triangles t;
    AddQuad(&t, {-size, 0, -size}, {0, 0, -size}, {0, 0, size}, {-size, 0, size});
    AddQuad(&t, {0, 0, -size}, {0, size, -size}, {0, size, size}, {0, 0, size});
    return t;
}

// An orthographic camera at `centre` looking straight down (-y), image right = +x, up = -z.
mini::ViewCamera TopDownOrthographic(const glm::dvec3& centre, double halfHeight, double aspect) {
    mini::GltfCamera c;
    c.name = "top-down";
    c.orthographic = true;
    c.ymag = halfHeight;
    c.xmag = halfHeight * aspect;
    c.znear = 0.1;
    c.zfar = 100.0;
    c.cameraToWorld = glm::dmat4(glm::dvec4(1, 0, 0, 0), glm::dvec4(0, 0, -1, 0),
                                 glm::dvec4(0, 1, 0, 0), glm::dvec4(centre, 1.0));
    return mini::FromGltf(c, aspect);
}

GroundTruthImage TraceOnce(const Triangles& triangles, const mini::ViewCamera& camera,
                           uint32_t width, uint32_t height, double radius, uint32_t rays,
                           unsigned threads = 0, uint32_t seed = 0) {
    TraceSettings settings;
    settings.radius = radius;
    settings.raysPerPixel = rays;
    settings.threads = threads;
    settings.seed = seed;
    return Tracer(triangles).Trace(camera, width, height, settings);
}

bool SameBits(const reference::Image<float>& a, const reference::Image<float>& b) {
    return a.width == b.width && a.height == b.height &&
           std::memcmp(a.texels.data(), b.texels.data(), a.texels.size() * sizeof(float)) == 0;
}

bool SameImage(const GroundTruthImage& a, const GroundTruthImage& b) {
    return SameBits(a.ao, b.ao) && SameBits(a.viewDepth, b.viewDepth) &&
           SameBits(a.variance, b.variance) && a.raysTraced == b.raysTraced;
}

// A directory of its own for each test that writes one.
std::string WorkDirectory(const std::string& name) {
    const std::filesystem::path dir = std::filesystem::path(HBAO_GROUND_TRUTH_TEST_WORK) /
                                      (name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

// The closed form of the cosine-weighted obscurance with falloff 1 - d^2/R^2 at distance t from
// the wall of an infinite right-angle crease (derived in README.md): with tau = t / R < 1,
//   O = ((1 + 2 tau^2) acos(tau) - 3 tau sqrt(1 - tau^2)) / pi, AO = 1 - O.
double CreaseClosedForm(double t, double radius) {
    const double tau = t / radius;
    if (tau >= 1.0) return 1.0;
    const double o =
        ((1.0 + 2.0 * tau * tau) * std::acos(tau) - 3.0 * tau * std::sqrt(1.0 - tau * tau)) /
        std::numbers::pi;
    return 1.0 - o;
}

// The same obscurance integrated numerically, straight from its definition: uniform over the
// projected unit disk (cosine-weighted hemisphere), a direction with horizontal component a
// towards the wall hits it at d = t / a. A midpoint rule over a (the chord in the other axis is
// exact: 2 sqrt(1 - a^2)).
double CreaseNumerical(double t, double radius) {
    constexpr int kSteps = 1 << 20;
    double sum = 0.0;
    for (int i = 0; i < kSteps; ++i) {
        const double a = (i + 0.5) / kSteps;  // (0, 1)
        const double d = t / a;
        if (d >= radius) continue;
        sum += (1.0 - d * d / (radius * radius)) * 2.0 * std::sqrt(1.0 - a * a);
    }
    return 1.0 - sum / kSteps / std::numbers::pi;
}

TEST(GroundTruth, CreaseClosedFormMatchesANumericalIntegral) {
    for (double tau : {0.0, 0.05, 0.2, 0.5, 0.8, 0.99, 1.2}) {
        EXPECT_NEAR(CreaseClosedForm(tau * 2.0, 2.0), CreaseNumerical(tau * 2.0, 2.0), 1e-7)
            << "tau " << tau;
    }
    EXPECT_NEAR(CreaseClosedForm(0.0, 1.0), 0.5, 1e-15);  // half the projected disk is the wall
}

TEST(GroundTruth, PrimaryRaysGoThroughPixelCentres) {
    const uint32_t w = 40, h = 24;
    const double aspect = double(w) / h;
    struct Case {
        mini::ViewCamera camera;
        bool infiniteFar;
    };
    const Case cases[] = {
        {mini::LookAtCamera({1, 2, 3}, {0, 0, 0}, glm::radians(60.0), aspect, 0.1, 50.0), false},
        {mini::LookAtCamera({1, 2, 3}, {0, 0, 0}, glm::radians(45.0), aspect, 0.05, 0.0), true},
        {TopDownOrthographic({0.5, 3.0, -1.0}, 2.0, aspect), false}};
    for (const Case& c : cases) {
        const mini::ViewCamera& camera = c.camera;
        const glm::dmat4 viewProjection = camera.projection * camera.view;
        const glm::dvec3 up(glm::inverse(camera.view) * glm::dvec4(0, 1, 0, 0));
        for (uint32_t y : {0u, 7u, h - 1}) {
            for (uint32_t x : {0u, 13u, w - 1}) {
                const PrimaryRay ray = PixelRay(camera, w, h, x, y);
                EXPECT_NEAR(glm::length(ray.direction), 1.0, 1e-12);
                for (double t : {0.0, 0.7, 5.0}) {
                    const glm::dvec4 clip =
                        viewProjection * glm::dvec4(ray.origin + t * ray.direction, 1.0);
                    EXPECT_NEAR(clip.x / clip.w, 2.0 * (x + 0.5) / w - 1.0, 1e-9);
                    EXPECT_NEAR(clip.y / clip.w, 2.0 * (y + 0.5) / h - 1.0, 1e-9);
                    if (t == 0.0) {
                        EXPECT_NEAR(clip.z / clip.w, 1.0, 1e-9);  // the near plane
                    }
                }
            }
        }
        // Row 0 is the top of the image (the projection's y flip).
        const PrimaryRay top = PixelRay(camera, w, h, 5, 0),
                         bottom = PixelRay(camera, w, h, 5, h - 1);
        if (camera.orthographic) {
            EXPECT_GT(glm::dot(top.origin, up), glm::dot(bottom.origin, up));
        } else {
            EXPECT_GT(glm::dot(top.direction, up), glm::dot(bottom.direction, up));
        }
        EXPECT_EQ(std::isinf(top.tMax), c.infiniteFar);
    }
}

// An unbounded plane occludes nothing: every pixel of it is exactly 1 (no ray of a hit point
// finds its own or its neighbour's triangle: the offset works), at the origin and far from it,
// axis-aligned or tilted, in perspective and orthographic views; the horizon rows are sky.
TEST(GroundTruth, InfinitePlaneSeenFromAboveIsUnoccluded) {
    const uint32_t w = 64, h = 36;
    const double aspect = double(w) / h;
    struct Case {
        const char* name;
        glm::dmat4 transform;
        bool orthographic;
    };
    const glm::dmat4 tilt =
        glm::rotate(glm::dmat4(1.0), glm::radians(37.0), glm::normalize(glm::dvec3(1, 0.2, 0.6)));
    const glm::dmat4 far = glm::translate(glm::dmat4(1.0), glm::dvec3(3000.0, -1200.0, 2500.0));
    for (const Case& c : {Case{"axis-aligned", glm::dmat4(1.0), false}, Case{"tilted", tilt, false},
                          Case{"tilted, far from the origin", far * tilt, false},
                          Case{"orthographic, tilted, far", far * tilt, true}}) {
        const Triangles plane = Plane(400.0, c.transform);
        const auto world = [&](double x, double y, double z) {
            return glm::dvec3(c.transform * glm::dvec4(x, y, z, 1.0));
        };
        mini::ViewCamera camera = mini::LookAtCamera(world(0, 1.5, 0), world(0, 0, 4.0),
                                                     glm::radians(60.0), aspect, 0.1, 0.0);
        if (c.orthographic) {
            // Straight down onto the plane, through its own normal.
            const glm::dvec3 eye = world(0, 5, 0), target = world(0, 0, 0);
            camera.view = glm::lookAtRH(eye, target, glm::dvec3(c.transform[2]));
            camera.projection = TopDownOrthographic({0, 0, 0}, 3.0, aspect).projection;
            camera.orthographic = true;
        }
        const GroundTruthImage image = TraceOnce(plane, camera, w, h, 2.0, 64);
        size_t planePixels = 0, sky = 0;
        for (size_t i = 0; i < image.ao.texels.size(); ++i) {
            EXPECT_EQ(image.ao.texels[i], 1.0f) << c.name << ", pixel " << i;
            if (std::isfinite(image.viewDepth.texels[i])) {
                ++planePixels;
                EXPECT_GT(image.viewDepth.texels[i], 0.0f);
            } else {
                ++sky;
            }
        }
        EXPECT_GT(planePixels, image.ao.texels.size() / 2) << c.name;
        if (!c.orthographic) {
            EXPECT_GT(sky, 0u) << c.name << ": the horizon rows see past it";
        }
    }
}

// The primary hit's view depth is the exact ray-plane intersection's.
TEST(GroundTruth, PrimaryHitViewDepthIsExact) {
    const uint32_t w = 48, h = 32;
    const mini::ViewCamera camera = mini::LookAtCamera({0.3, 2.0, -1.0}, {0.0, 0.0, 3.0},
                                                       glm::radians(50.0), double(w) / h, 0.1, 80);
    const GroundTruthImage image = TraceOnce(Plane(50.0), camera, w, h, 1.0, 4);
    size_t checked = 0;
    for (uint32_t y = 0; y < h; ++y) {
        for (uint32_t x = 0; x < w; ++x) {
            const PrimaryRay ray = PixelRay(camera, w, h, x, y);
            const double t = -ray.origin.y / ray.direction.y;
            if (!(t > 0.0) || t > ray.tMax || std::abs((ray.origin + t * ray.direction).x) > 49.0 ||
                std::abs((ray.origin + t * ray.direction).z) > 49.0) {
                continue;
            }
            const glm::dvec4 p = camera.view * glm::dvec4(ray.origin + t * ray.direction, 1.0);
            EXPECT_NEAR(image.viewDepth.At(x, y), -p.z, 2e-5 * -p.z) << x << ", " << y;
            ++checked;
        }
    }
    EXPECT_GT(checked, size_t{w} * h / 2);
}

// A floor and a wall at a right angle: the AO of a floor pixel at distance t from the wall is
// the closed form CreaseClosedForm, within the estimator's own noise. Each column of the
// top-down view is one distance; its rows are independent estimates, averaged.
TEST(GroundTruth, RightAngleCreaseMatchesTheClosedForm) {
    const uint32_t w = 96, h = 24;  // 1/32 m pixels over x in [-3, 0]
    const mini::ViewCamera camera = TopDownOrthographic({-1.5, 5.0, 0.0}, 0.375, double(w) / h);
    for (double radius : {1.0, 2.0}) {
        const GroundTruthImage image = TraceOnce(Crease(40.0), camera, w, h, radius, 1024);
        double worstSigma = 0.0;
        for (double tOverR : {0.02, 0.1, 0.25, 0.5, 0.75, 0.95, 1.2}) {
            const double wanted = tOverR * radius;
            if (wanted > 2.95) continue;
            uint32_t column = 0;
            double best = 1e9;
            for (uint32_t x = 0; x < w; ++x) {
                const double t = -PixelRay(camera, w, h, x, 0).origin.x;
                if (std::abs(t - wanted) < best) best = std::abs(t - wanted), column = x;
            }
            const double t = -PixelRay(camera, w, h, column, 0).origin.x;
            double sum = 0.0, variance = 0.0;
            for (uint32_t y = 0; y < h; ++y) {
                sum += image.ao.At(column, y);
                variance += image.variance.At(column, y);
            }
            const double mean = sum / h;
            const double sigma = std::sqrt(variance) / h;  // of the mean (an upper bound)
            worstSigma = std::max(worstSigma, sigma);
            const double expected = CreaseClosedForm(t, radius);
            // 4 sigma of the (conservative) noise, plus 2e-4 for the ray offset and float rays.
            EXPECT_NEAR(mean, expected, 4.0 * sigma + 2e-4)
                << "R " << radius << ", t " << t << " (sigma " << sigma << ")";
            std::printf("  R %.0f m, t %.4f m: ground truth %.5f, closed form %.5f, sigma %.5f\n",
                        radius, t, mean, expected, sigma);
        }
        EXPECT_LT(worstSigma, 0.004) << "the test must resolve the closed form";
    }
}

TEST(GroundTruth, SameImageForAnyThreadCount) {
    mini::GltfScene scene;
    ASSERT_TRUE(mini::LoadGltfScene(HBAO_COURTYARD, &scene).ok);
    const Triangles triangles = FromGltf(scene);
    const uint32_t w = 48, h = 27;
    const mini::ViewCamera camera = mini::FromGltf(scene.cameras[1], double(w) / h);
    const Tracer tracer(triangles);
    TraceSettings settings;
    settings.raysPerPixel = 64;
    settings.threads = 1;
    const GroundTruthImage one = tracer.Trace(camera, w, h, settings);
    for (unsigned threads : {2u, 3u, 7u}) {
        settings.threads = threads;
        EXPECT_TRUE(SameImage(one, tracer.Trace(camera, w, h, settings))) << threads;
    }
    settings.seed = 1;
    EXPECT_FALSE(SameBits(one.ao, tracer.Trace(camera, w, h, settings).ao))
        << "another seed is another estimate";
}

TEST(GroundTruth, CacheHitReturnsTheIdenticalImageAndAChangedKeyMisses) {
    const std::string dir = WorkDirectory("cache");
    Triangles scene = Crease(10.0);
    AddQuad(&scene, {-1, 0.5, -0.3}, {-0.5, 0.5, -0.3}, {-0.5, 0.5, 0.3}, {-1, 0.5, 0.3});
    const uint32_t w = 32, h = 18;
    const mini::ViewCamera camera = mini::LookAtCamera({-2.5, 1.5, -2.0}, {-0.5, 0.3, 0.0},
                                                       glm::radians(60.0), double(w) / h, 0.1, 40);
    TraceSettings settings;
    settings.raysPerPixel = 32;
    settings.radius = 1.0;

    CachedTraceInfo info;
    const GroundTruthImage traced = TraceWithCache(scene, camera, w, h, settings, dir, &info);
    EXPECT_FALSE(info.cacheHit);
    const std::filesystem::path file =
        std::filesystem::path(dir) /
        CacheFileName(MakeCacheKey(SceneHash(scene), camera, w, h, settings));
    ASSERT_TRUE(std::filesystem::exists(file));
    EXPECT_LT(std::filesystem::file_size(file), size_t{4096} + 3 * 4 * w * h);

    const GroundTruthImage cached = TraceWithCache(scene, camera, w, h, settings, dir, &info);
    EXPECT_TRUE(info.cacheHit);
    EXPECT_EQ(info.buildMilliseconds, 0.0);
    EXPECT_TRUE(SameImage(traced, cached));
    EXPECT_TRUE(SameImage(traced, TraceOnce(scene, camera, w, h, 1.0, 32)))
        << "the cache stores what the tracer gives";

    // Every field of the key misses when it changes.
    const auto misses = [&](const Triangles& t, const mini::ViewCamera& c, uint32_t width,
                            const TraceSettings& s) {
        CachedTraceInfo i;
        TraceWithCache(t, c, width, h, s, dir, &i);
        return !i.cacheHit;
    };
    TraceSettings s = settings;
    s.radius = 1.5;
    EXPECT_TRUE(misses(scene, camera, w, s)) << "radius";
    s = settings;
    s.raysPerPixel = 33;
    EXPECT_TRUE(misses(scene, camera, w, s)) << "rays per pixel";
    s = settings;
    s.seed = 7;
    EXPECT_TRUE(misses(scene, camera, w, s)) << "seed";
    EXPECT_TRUE(misses(scene, camera, w + 1, settings)) << "width";
    mini::ViewCamera moved = camera;
    moved.view[3][0] += 1e-6;
    EXPECT_TRUE(misses(scene, moved, w, settings)) << "view matrix";
    moved = camera;
    moved.projection[0][0] *= 1.001;
    EXPECT_TRUE(misses(scene, moved, w, settings)) << "projection matrix";
    Triangles changed = scene;
    changed.positions.back().y += 0.01f;
    EXPECT_TRUE(misses(changed, camera, w, settings)) << "scene";
    s = settings;
    s.threads = 3;
    s.progress = [](uint32_t, uint32_t) {};
    EXPECT_FALSE(misses(scene, camera, w, s)) << "threads and progress are not part of the key";

    // A truncated or corrupt entry is a miss, and is rewritten.
    std::filesystem::resize_file(file, std::filesystem::file_size(file) - 5);
    EXPECT_TRUE(misses(scene, camera, w, settings)) << "truncated";
    EXPECT_FALSE(misses(scene, camera, w, settings)) << "rewritten";
    {
        std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(200);
        f.put('\x5a');
    }
    EXPECT_TRUE(misses(scene, camera, w, settings)) << "corrupt";
    std::filesystem::remove_all(dir);
}

// The ground truth and the converged HBAO+ estimator on the courtyard's figure view, the
// estimator reading the primary hits' depths (the tool compares on the rasterised depth too).
// Their difference is HBAO+'s approximation, not an error of either: only what holds for any
// scene is asserted.
TEST(GroundTruth, CourtyardFigureAgainstTheConvergedEstimator) {
    mini::GltfScene scene;
    ASSERT_TRUE(mini::LoadGltfScene(HBAO_COURTYARD, &scene).ok);
    const uint32_t w = 96, h = 54;
    const mini::ViewCamera camera = mini::FromGltf(scene.cameras[1], double(w) / h);
    for (double radius : {1.0, 2.0}) {
        const GroundTruthImage truth = TraceOnce(FromGltf(scene), camera, w, h, radius, 256);
        ConvergedSettings settings;
        settings.radius = static_cast<float>(radius);
        ConvergedInputs inputs;
        inputs.depth.type = DepthType::ViewDepths;
        inputs.depth.projection = camera.ForLibrary();
        inputs.depthTexture = &truth.viewDepth;
        const ConvergedResult converged = RunConvergedEstimator(inputs, settings);
        ASSERT_TRUE(converged.result.Ok()) << converged.result.detail;

        double sum2 = 0.0, sum = 0.0;
        size_t geometry = 0, sky = 0;
        for (size_t i = 0; i < truth.ao.texels.size(); ++i) {
            const double g = truth.ao.texels[i], e = converged.ao.texels[i];
            ASSERT_TRUE(std::isfinite(g) && std::isfinite(e)) << i;
            EXPECT_GE(g, 0.0);
            EXPECT_LE(g, 1.0);
            EXPECT_GE(e, 0.0);
            EXPECT_LE(e, 1.0);
            if (std::isfinite(truth.viewDepth.texels[i])) {
                sum2 += (e - g) * (e - g);
                sum += e - g;
                ++geometry;
            } else {
                EXPECT_EQ(g, 1.0) << "sky " << i;
                EXPECT_EQ(e, 1.0) << "sky " << i;
                ++sky;
            }
        }
        ASSERT_GT(geometry, 0u);
        std::printf(
            "  courtyard figure %ux%u, R %.0f m: converged - ground truth over %zu "
            "geometry px: RMSE %.4f, mean %+.4f (%zu sky px)\n",
            w, h, radius, geometry, std::sqrt(sum2 / double(geometry)), sum / double(geometry),
            sky);
    }
}

}  // namespace
}  // namespace hbao::groundtruth

// The Embree tracer of GroundTruth.h: primary rays, cosine-weighted AO rays, rows over threads.
#include "GroundTruth.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <limits>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <thread>

namespace hbao::groundtruth {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// The AO ray offset relative to the scale of the hit (GroundTruth.h): 2^-16.
constexpr double kOffsetScale = 1.0 / 65536.0;

uint64_t SplitMix64(uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

uint32_t ReverseBits(uint32_t v) {
    v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
    v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
    v = ((v >> 4) & 0x0F0F0F0Fu) | ((v & 0x0F0F0F0Fu) << 4);
    v = ((v >> 8) & 0x00FF00FFu) | ((v & 0x00FF00FFu) << 8);
    return (v >> 16) | (v << 16);
}

// The second dimension of Sobol's sequence (primitive polynomial x + 1): its generator matrix is
// Pascal's triangle mod 2, so each direction number is the previous one XOR itself shifted.
uint32_t Sobol2(uint32_t i) {
    uint32_t result = 0;
    for (uint32_t v = 1u << 31; i != 0; i >>= 1, v ^= v >> 1)
        if (i & 1u) result ^= v;
    return result;
}

double ToUnit(uint32_t bits) {
    return bits * (1.0 / 4294967296.0);  // [0, 1)
}

// Shirley and Chiu's concentric map from the unit square to the unit disk (area-preserving and
// low-distortion, so the stratification of the points survives).
void ConcentricDisk(double u, double v, double* x, double* y) {
    const double a = 2.0 * u - 1.0, b = 2.0 * v - 1.0;
    if (a == 0.0 && b == 0.0) {
        *x = *y = 0.0;
        return;
    }
    double r, phi;
    if (std::abs(a) > std::abs(b)) {
        r = a;
        phi = (std::numbers::pi / 4.0) * (b / a);
    } else {
        r = b;
        phi = (std::numbers::pi / 2.0) - (std::numbers::pi / 4.0) * (a / b);
    }
    *x = r * std::cos(phi);
    *y = r * std::sin(phi);
}

// An orthonormal basis around the unit vector n (Duff et al., "Building an Orthonormal Basis,
// Revisited", 2017): no branch on a threshold, no loss of precision near any axis.
void Basis(const glm::dvec3& n, glm::dvec3* t, glm::dvec3* b) {
    const double sign = std::copysign(1.0, n.z);
    const double a = -1.0 / (sign + n.z);
    const double c = n.x * n.y * a;
    *t = glm::dvec3(1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x);
    *b = glm::dvec3(c, sign + n.y * n.y * a, -n.y);
}

double MaxAbs(const glm::dvec3& v) {
    return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

RTCRayHit MakeRay(const glm::dvec3& origin, const glm::dvec3& direction, double tMax) {
    RTCRayHit r{};
    r.ray.org_x = static_cast<float>(origin.x);
    r.ray.org_y = static_cast<float>(origin.y);
    r.ray.org_z = static_cast<float>(origin.z);
    r.ray.dir_x = static_cast<float>(direction.x);
    r.ray.dir_y = static_cast<float>(direction.y);
    r.ray.dir_z = static_cast<float>(direction.z);
    r.ray.tnear = 0.0f;
    r.ray.tfar =
        std::isfinite(tMax) ? static_cast<float>(tMax) : std::numeric_limits<float>::infinity();
    r.ray.mask = 0xFFFFFFFFu;
    r.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    r.hit.primID = RTC_INVALID_GEOMETRY_ID;
    r.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    return r;
}

// Primary rays: the inverse of the view-projection, computed once per image.
class RayGenerator {
public:
    RayGenerator(const mini::ViewCamera& camera, uint32_t width, uint32_t height)
        : clipToWorld_(glm::inverse(camera.projection * camera.view)),
          width_(width),
          height_(height) {}

    PrimaryRay Ray(uint32_t x, uint32_t y) const {
        // Vulkan NDC: x right, y = -1 on the first row (the projection flips y), and reversed-Z:
        // the near plane at z = 1, the far plane (or infinity) at z = 0.
        const double ndcX = 2.0 * (x + 0.5) / width_ - 1.0;
        const double ndcY = 2.0 * (y + 0.5) / height_ - 1.0;
        const auto unproject = [&](double ndcZ) {
            return clipToWorld_ * glm::dvec4(ndcX, ndcY, ndcZ, 1.0);
        };
        const glm::dvec4 nearPoint = unproject(1.0), midPoint = unproject(0.5),
                         farPoint = unproject(0.0);
        PrimaryRay ray;
        ray.origin = glm::dvec3(nearPoint) / nearPoint.w;
        ray.direction = glm::normalize(glm::dvec3(midPoint) / midPoint.w - ray.origin);
        // An infinite far plane unprojects to a point at infinity (w = 0).
        if (std::abs(farPoint.w) > 1e-12 * MaxAbs(glm::dvec3(farPoint))) {
            const glm::dvec3 far = glm::dvec3(farPoint) / farPoint.w;
            ray.tMax = glm::dot(far - ray.origin, ray.direction);
        } else {
            ray.tMax = kInfinity;
        }
        return ray;
    }

private:
    glm::dmat4 clipToWorld_;
    uint32_t width_, height_;
};

}  // namespace

Triangles FromGltf(const mini::GltfScene& scene) {
    Triangles out;
    out.positions.reserve(scene.vertices.size());
    for (const mini::GltfVertex& v : scene.vertices)
        out.positions.emplace_back(v.position[0], v.position[1], v.position[2]);
    out.indices = scene.indices;
    return out;
}

uint64_t SceneHash(const Triangles& triangles) {
    uint64_t h = 0xCBF29CE484222325ull;
    const auto feed = [&h](const void* data, size_t size) {
        const auto* bytes = static_cast<const unsigned char*>(data);
        for (size_t i = 0; i < size; ++i) {
            h ^= bytes[i];
            h *= 0x100000001B3ull;
        }
    };
    const uint64_t counts[2] = {triangles.positions.size(), triangles.indices.size()};
    feed(counts, sizeof(counts));
    feed(triangles.positions.data(), triangles.positions.size() * sizeof(glm::vec3));
    feed(triangles.indices.data(), triangles.indices.size() * sizeof(uint32_t));
    return h;
}

PrimaryRay PixelRay(const mini::ViewCamera& camera, uint32_t width, uint32_t height, uint32_t x,
                    uint32_t y) {
    return RayGenerator(camera, width, height).Ray(x, y);
}

struct Tracer::Embree {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    std::mutex mutex;
    std::string error;  // Embree's first error message

    ~Embree() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
    // Embree reports errors through a callback (it may run on Embree's own threads): recorded,
    // then turned into an exception by Check on the calling thread.
    static void OnError(void* user, RTCError code, const char* message) {
        auto* self = static_cast<Embree*>(user);
        const std::lock_guard<std::mutex> lock(self->mutex);
        if (self->error.empty()) {
            self->error = "error " + std::to_string(static_cast<int>(code)) + ": " +
                          (message ? message : "(no message)");
        }
    }
    void Check(const char* what) {
        const RTCError code = rtcGetDeviceError(device);
        const std::lock_guard<std::mutex> lock(mutex);
        if (code != RTC_ERROR_NONE || !error.empty()) {
            throw std::runtime_error(
                std::string("Embree: ") + what + ": " +
                (error.empty() ? std::to_string(static_cast<int>(code)) : error));
        }
    }
};

Tracer::Tracer(const Triangles& triangles)
    : embree_(std::make_unique<Embree>()),
      positions_(triangles.positions),
      indices_(triangles.indices) {
    const auto start = std::chrono::steady_clock::now();
    if (indices_.size() % 3 != 0)
        throw std::invalid_argument("ground truth: the index count is not a multiple of 3");
    for (uint32_t index : indices_) {
        if (index >= positions_.size())
            throw std::invalid_argument("ground truth: an index is out of range");
    }
    embree_->device = rtcNewDevice("verbose=0");
    if (embree_->device == nullptr) {
        throw std::runtime_error("Embree: rtcNewDevice failed with error " +
                                 std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))));
    }
    rtcSetDeviceErrorFunction(embree_->device, &Embree::OnError, embree_.get());
    embree_->scene = rtcNewScene(embree_->device);
    embree_->Check("rtcNewScene");
    // Robust traversal: no ray slips between two triangles sharing an edge.
    rtcSetSceneFlags(embree_->scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(embree_->scene, RTC_BUILD_QUALITY_HIGH);
    if (!indices_.empty()) {
        RTCGeometry geometry = rtcNewGeometry(embree_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
        // Embree's own buffers: they carry the padding its SIMD loads read past the end.
        auto* vertices = static_cast<float*>(
            rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                    3 * sizeof(float), positions_.size()));
        auto* index = static_cast<uint32_t*>(
            rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                    3 * sizeof(uint32_t), indices_.size() / 3));
        for (size_t i = 0; i < positions_.size(); ++i) {
            vertices[3 * i + 0] = positions_[i].x;
            vertices[3 * i + 1] = positions_[i].y;
            vertices[3 * i + 2] = positions_[i].z;
        }
        std::copy(indices_.begin(), indices_.end(), index);
        rtcCommitGeometry(geometry);
        rtcAttachGeometry(embree_->scene, geometry);
        rtcReleaseGeometry(geometry);
    }
    rtcCommitScene(embree_->scene);
    embree_->Check("building the scene");
    buildMilliseconds_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

Tracer::~Tracer() = default;

GroundTruthImage Tracer::Trace(const mini::ViewCamera& camera, uint32_t width, uint32_t height,
                               const TraceSettings& settings) const {
    if (width == 0 || height == 0) throw std::invalid_argument("ground truth: empty image");
    if (settings.raysPerPixel == 0) throw std::invalid_argument("ground truth: 0 rays per pixel");
    if (!(settings.radius > 0.0) || !std::isfinite(settings.radius))
        throw std::invalid_argument("ground truth: the radius must be finite and > 0");

    GroundTruthImage out;
    out.ao = reference::Image<float>(width, height, 1, 1.0f);
    out.viewDepth =
        reference::Image<float>(width, height, 1, std::numeric_limits<float>::infinity());
    out.variance = reference::Image<float>(width, height, 1, 0.0f);
    out.raysPerPixel = settings.raysPerPixel;

    const double radius = settings.radius;
    const uint32_t n = settings.raysPerPixel;
    const RayGenerator rays(camera, width, height);
    const glm::dmat4& worldToView = camera.view;
    std::atomic<uint32_t> nextRow{0}, rowsDone{0};
    std::mutex doneMutex;
    std::condition_variable doneSignal;
    unsigned workersDone = 0;
    std::atomic<uint64_t> raysTraced{0};

    const auto traceRows = [&] {
        RTCIntersectContext context;
        uint64_t traced = 0;
        for (uint32_t y = nextRow.fetch_add(1); y < height; y = nextRow.fetch_add(1)) {
            for (uint32_t x = 0; x < width; ++x) {
                rtcInitIntersectContext(&context);
                const PrimaryRay primary = rays.Ray(x, y);
                RTCRayHit hit = MakeRay(primary.origin, primary.direction, primary.tMax);
                rtcIntersect1(embree_->scene, &context, &hit);
                ++traced;
                if (hit.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;  // sky: AO 1

                const uint32_t* tri = &indices_[3 * static_cast<size_t>(hit.hit.primID)];
                const glm::dvec3 v0(positions_[tri[0]]), v1(positions_[tri[1]]),
                    v2(positions_[tri[2]]);
                // On the triangle's plane, whatever the float error of the hit distance.
                const glm::dvec3 p =
                    v0 + double(hit.hit.u) * (v1 - v0) + double(hit.hit.v) * (v2 - v0);
                glm::dvec3 normal = glm::cross(v1 - v0, v2 - v0);
                const double area2 = glm::length(normal);
                normal = area2 > 0.0 ? normal / area2 : -primary.direction;
                if (glm::dot(normal, primary.direction) > 0.0) normal = -normal;
                const glm::dvec4 viewPoint = worldToView * glm::dvec4(p, 1.0);
                out.viewDepth.At(x, y) = static_cast<float>(-viewPoint.z);

                const double longestEdge =
                    std::sqrt(std::max({glm::dot(v1 - v0, v1 - v0), glm::dot(v2 - v1, v2 - v1),
                                        glm::dot(v0 - v2, v0 - v2)}));
                const double eps = kOffsetScale * std::max(MaxAbs(p), longestEdge);
                const glm::dvec3 origin = p + eps * normal;
                glm::dvec3 tangent, bitangent;
                Basis(normal, &tangent, &bitangent);

                const uint64_t pixelHash =
                    SplitMix64(SplitMix64(settings.seed) ^ ((uint64_t{y} << 32) | x));
                const uint32_t shiftU = static_cast<uint32_t>(pixelHash);
                const uint32_t shiftV = static_cast<uint32_t>(pixelHash >> 32);
                double sum = 0.0, sum2 = 0.0;
                for (uint32_t i = 0; i < n; ++i) {
                    double dx, dy;
                    ConcentricDisk(ToUnit(ReverseBits(i) ^ shiftU), ToUnit(Sobol2(i) ^ shiftV), &dx,
                                   &dy);
                    const double dz = std::sqrt(std::max(0.0, 1.0 - dx * dx - dy * dy));
                    const glm::dvec3 w = dx * tangent + dy * bitangent + dz * normal;
                    RTCRayHit ao = MakeRay(origin, w, radius);
                    rtcInitIntersectContext(&context);
                    rtcIntersect1(embree_->scene, &context, &ao);
                    if (ao.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
                    const double d = ao.ray.tfar;
                    const double f = std::clamp(1.0 - (d * d) / (radius * radius), 0.0, 1.0);
                    sum += f;
                    sum2 += f * f;
                }
                traced += n;
                const double mean = sum / n;
                out.ao.At(x, y) = static_cast<float>(1.0 - mean);
                const double variance =
                    n > 1 ? std::max(0.0, (sum2 - sum * mean) / (n - 1)) / n : 0.0;
                out.variance.At(x, y) = static_cast<float>(variance);
            }
            rowsDone.fetch_add(1);
        }
        raysTraced.fetch_add(traced);
        const std::lock_guard<std::mutex> lock(doneMutex);
        ++workersDone;
        doneSignal.notify_all();
    };

    unsigned threads =
        settings.threads != 0 ? settings.threads : std::thread::hardware_concurrency();
    threads = std::clamp(threads, 1u, height);
    std::vector<std::thread> workers;
    workers.reserve(threads);
    for (unsigned t = 0; t < threads; ++t)
        workers.emplace_back(traceRows);
    if (settings.progress) {
        std::unique_lock<std::mutex> lock(doneMutex);
        while (!doneSignal.wait_for(lock, std::chrono::milliseconds(100),
                                    [&] { return workersDone == threads; })) {
            lock.unlock();
            settings.progress(rowsDone.load(), height);
            lock.lock();
        }
    }
    for (std::thread& w : workers)
        w.join();
    if (settings.progress) settings.progress(height, height);
    embree_->Check("tracing");
    out.raysTraced = raysTraced.load();
    return out;
}

std::function<void(uint32_t, uint32_t)> StderrProgressBar(std::string label) {
    return [label = std::move(label), last = -1](uint32_t done, uint32_t total) mutable {
        constexpr int kWidth = 30;
        const int percent = total ? static_cast<int>(100 * uint64_t{done} / total) : 100;
        if (percent == last) return;
        last = percent;
        const int filled = kWidth * percent / 100;
        std::fprintf(stderr, "\r  %s [%.*s%.*s] %3d%%", label.c_str(), filled,
                     "##############################", kWidth - filled,
                     "..............................", percent);
        if (done >= total) std::fprintf(stderr, "\n");
        std::fflush(stderr);
    };
}

}  // namespace hbao::groundtruth

#include "ProceduralScene.h"

#include <cmath>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>
#include <limits>
#include <numbers>

namespace hbao::scenes {
namespace {

constexpr double kNoHit = std::numeric_limits<double>::infinity();

struct Hit {
    double t = kNoHit;
    glm::dvec3 normal{0.0};
};

void IntersectPlane(const Primitive& p, const glm::dvec3& o, const glm::dvec3& d, Hit* hit) {
    const glm::dvec3 n = glm::normalize(p.b);
    const double denom = glm::dot(n, d);
    if (std::abs(denom) < 1e-12) return;
    const double t = glm::dot(p.a - o, n) / denom;
    if (t > 1e-9 && t < hit->t) *hit = Hit{t, denom < 0.0 ? n : -n};
}

void IntersectSphere(const Primitive& p, const glm::dvec3& o, const glm::dvec3& d, Hit* hit) {
    const glm::dvec3 oc = o - p.a;
    const double b = glm::dot(oc, d);
    const double c = glm::dot(oc, oc) - p.radius * p.radius;
    const double disc = b * b - c;
    if (disc < 0.0) return;
    const double root = std::sqrt(disc);
    double t = -b - root;
    if (t <= 1e-9) t = -b + root;
    if (t > 1e-9 && t < hit->t) *hit = Hit{t, glm::normalize(o + t * d - p.a)};
}

void IntersectBox(const Primitive& p, const glm::dvec3& o, const glm::dvec3& d, Hit* hit) {
    double tNear = -kNoHit, tFar = kNoHit;
    int nearAxis = -1;
    for (int axis = 0; axis < 3; ++axis) {
        if (std::abs(d[axis]) < 1e-15) {
            if (o[axis] < p.a[axis] || o[axis] > p.b[axis]) return;
            continue;
        }
        double t0 = (p.a[axis] - o[axis]) / d[axis];
        double t1 = (p.b[axis] - o[axis]) / d[axis];
        if (t0 > t1) std::swap(t0, t1);
        if (t0 > tNear) {
            tNear = t0;
            nearAxis = axis;
        }
        tFar = std::min(tFar, t1);
    }
    if (tNear > tFar || tNear <= 1e-9 || nearAxis < 0 || tNear >= hit->t) return;
    glm::dvec3 n(0.0);
    n[nearAxis] = d[nearAxis] > 0.0 ? -1.0 : 1.0;
    *hit = Hit{tNear, n};
}

Hit Trace(const Scene& scene, const glm::dvec3& o, const glm::dvec3& d, bool skipForeground) {
    Hit hit;
    for (const Primitive& p : scene.primitives) {
        if (skipForeground && p.foreground) continue;
        switch (p.kind) {
            case Primitive::Kind::Plane:
                IntersectPlane(p, o, d, &hit);
                break;
            case Primitive::Kind::Sphere:
                IntersectSphere(p, o, d, &hit);
                break;
            case Primitive::Kind::Box:
                IntersectBox(p, o, d, &hit);
                break;
        }
    }
    return hit;
}

Primitive Box(glm::dvec3 lo, glm::dvec3 hi, bool foreground = false) {
    Primitive p;
    p.kind = Primitive::Kind::Box;
    p.a = lo;
    p.b = hi;
    p.foreground = foreground;
    return p;
}

Primitive Plane(glm::dvec3 point, glm::dvec3 normal) {
    Primitive p;
    p.kind = Primitive::Kind::Plane;
    p.a = point;
    p.b = normal;
    return p;
}

Primitive Sphere(glm::dvec3 centre, double radius, bool foreground = false) {
    Primitive p;
    p.kind = Primitive::Kind::Sphere;
    p.a = centre;
    p.radius = radius;
    p.foreground = foreground;
    return p;
}

}  // namespace

Matrix4 ToMatrix4(const glm::dmat4& matrix, MatrixLayout layout) {
    Matrix4 out;
    out.layout = layout;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
            const int index = layout == MatrixLayout::RowMajor ? 4 * r + c : 4 * c + r;
            out.m[index] = static_cast<float>(matrix[c][r]);  // GLM indexes [column][row]
        }
    return out;
}

Projection ToProjection(const Camera& camera, MatrixLayout layout) {
    Projection p;
    p.matrix = ToMatrix4(camera.projection, layout);
    p.clipDepthRange = camera.clipDepthRange;
    p.ndcYAtFirstRow = camera.ndcYAtFirstRow;
    p.depthDirection = camera.depthDirection;
    return p;
}

RenderedScene Render(const Scene& scene, const Camera& camera, const RenderOptions& options) {
    using reference::Float4;
    using reference::Image;
    const uint32_t w = options.width, h = options.height, samples = options.sampleCount;
    RenderedScene out;
    out.hardwareDepth = Image<float>(w, h, samples);
    out.viewDepth = Image<float>(w, h, samples);
    out.secondHardwareDepth = Image<float>(w, h, samples);
    out.secondViewDepth = Image<float>(w, h, samples);
    out.worldNormals = Image<Float4>(w, h, samples);
    out.hit = Image<uint8_t>(w, h, 1, 0);

    const glm::dmat4 invProjection = glm::inverse(camera.projection);
    const glm::dmat4 invView = glm::inverse(camera.view);
    const bool zeroToOne = camera.clipDepthRange == ClipDepthRange::ZeroToOne;
    const bool reversed = camera.depthDirection == DepthDirection::Reversed ||
                          (!camera.orthographic && camera.projection[3][2] > 0.0);
    const float farValue = reversed ? options.depthMin : options.depthMax;
    const double ndcNear = reversed ? 1.0 : (zeroToOne ? 0.0 : -1.0);
    const double ndcFar = reversed ? (zeroToOne ? 0.0 : -1.0) : 1.0;

    for (uint32_t y = 0; y < h; ++y) {
        for (uint32_t x = 0; x < w; ++x) {
            const double ndcX = 2.0 * (x + 0.5) / w - 1.0;
            const double v = (y + 0.5) / h;
            const double ndcY =
                camera.ndcYAtFirstRow == NdcYAtFirstRow::PlusOne ? 1.0 - 2.0 * v : 2.0 * v - 1.0;
            glm::dvec3 origin, direction;
            if (camera.orthographic) {
                const glm::dvec4 a = invProjection * glm::dvec4(ndcX, ndcY, ndcNear, 1.0);
                const glm::dvec4 b = invProjection * glm::dvec4(ndcX, ndcY, ndcFar, 1.0);
                origin = glm::dvec3(a) / a.w;
                direction = glm::normalize(glm::dvec3(b) / b.w - origin);
            } else {
                const glm::dvec4 a = invProjection * glm::dvec4(ndcX, ndcY, 0.5, 1.0);
                origin = glm::dvec3(0.0);
                direction = glm::normalize(glm::dvec3(a) / a.w);
            }
            const glm::dvec3 worldOrigin = glm::dvec3(invView * glm::dvec4(origin, 1.0));
            const glm::dvec3 worldDirection =
                glm::normalize(glm::dvec3(invView * glm::dvec4(direction, 0.0)));

            for (int layer = 0; layer < 2; ++layer) {
                const Hit hit = Trace(scene, worldOrigin, worldDirection, layer == 1);
                float hardware = farValue;
                float viewDepth = std::numeric_limits<float>::infinity();
                if (hit.t < kNoHit) {
                    const glm::dvec3 p = worldOrigin + hit.t * worldDirection;
                    const glm::dvec4 viewPos = camera.view * glm::dvec4(p, 1.0);
                    const glm::dvec4 clip = camera.projection * viewPos;
                    const double zNdc = clip.z / clip.w;
                    const double normalized = zeroToOne ? zNdc : 0.5 * zNdc + 0.5;
                    const bool beyondFar = reversed ? normalized <= 0.0 : normalized >= 1.0;
                    if (!beyondFar) {
                        hardware = static_cast<float>(
                            options.depthMin + normalized * (options.depthMax - options.depthMin));
                        viewDepth = static_cast<float>(camera.orthographic ? viewPos.z : clip.w);
                        if (layer == 0) {
                            out.hit.At(x, y) = 1;
                            const glm::dvec3 e = hit.normal * 0.5 + 0.5;
                            for (uint32_t s = 0; s < samples; ++s) {
                                out.worldNormals.At(x, y, s) =
                                    Float4{static_cast<float>(e.x), static_cast<float>(e.y),
                                           static_cast<float>(e.z), 1.0f};
                            }
                        }
                    }
                }
                Image<float>& hw = layer == 0 ? out.hardwareDepth : out.secondHardwareDepth;
                Image<float>& vd = layer == 0 ? out.viewDepth : out.secondViewDepth;
                for (uint32_t s = 0; s < samples; ++s) {
                    // Samples past 0 hold a wrong depth on purpose: only sample 0 may be read.
                    hw.At(x, y, s) = s == 0 ? hardware : 0.5f * hardware;
                    vd.At(x, y, s) = s == 0 ? viewDepth : 0.5f * viewDepth;
                }
            }
        }
    }
    return out;
}

Scene FlatFloor() {
    return Scene{"flat-floor", {Plane({0, 0, 0}, {0, 1, 0})}};
}

Scene Crease(double angleDegrees) {
    const double a = angleDegrees * std::numbers::pi / 180.0;
    // The floor is the half-plane x < 0; the wall rises from the z axis at `a` from the floor.
    return Scene{"crease",
                 {Plane({0, 0, 0}, {0, 1, 0}), Plane({0, 0, 0}, {-std::sin(a), -std::cos(a), 0})}};
}

Scene FigureBeforeWall() {
    return Scene{"figure-before-wall",
                 {Plane({0, 0, 0}, {0, 1, 0}), Plane({0, 0, 6}, {0, 0, -1}),
                  Box({-1.5, 0.0, 3.8}, {1.5, 0.5, 4.3}, true)}};
}

Scene Courtyard() {
    Scene s{"courtyard", {}};
    s.primitives.push_back(Plane({0, 0, 0}, {0, 1, 0}));       // ground
    s.primitives.push_back(Box({-8, 0, 8}, {8, 4, 8.6}));      // back wall
    s.primitives.push_back(Box({-8.6, 0, -2}, {-8, 4, 8.6}));  // left wall
    for (int i = 0; i < 4; ++i) {                              // columns by the wall
        const double x = -6.0 + 4.0 * i;
        s.primitives.push_back(Box({x - 0.3, 0, 6.9}, {x + 0.3, 3.6, 7.5}));
    }
    for (int i = 0; i < 3; ++i) {  // steps
        s.primitives.push_back(Box({2.0, 0, 3.0 + 0.4 * i}, {6.0, 0.2 * (i + 1), 8.0}));
    }
    s.primitives.push_back(Box({-8, 0, 7}, {-7, 1, 8}));            // box in the corner
    s.primitives.push_back(Box({-5, 0.9, 1.0}, {-1, 0.95, 1.05}));  // railing bar
    for (int i = 0; i < 5; ++i) {
        const double x = -5.0 + i;
        s.primitives.push_back(Box({x, 0, 1.0}, {x + 0.05, 0.9, 1.05}));  // railing posts
    }
    s.primitives.push_back(Sphere({1.0, 1.0, 4.0}, 0.7, true));  // the figure
    return s;
}

Camera LookAt(Convention convention, const glm::dvec3& eye, const glm::dvec3& target,
              double fovYDegrees, double aspect, double nearPlane, double farPlane,
              double orthoHeight, const glm::dvec3& up) {
    const double fov = fovYDegrees * std::numbers::pi / 180.0;
    Camera c;
    switch (convention) {
        case Convention::D3D:
            c.view = glm::lookAtLH(eye, target, up);
            c.projection = glm::perspectiveLH_ZO(fov, aspect, nearPlane, farPlane);
            break;
        case Convention::GL:
            c.view = glm::lookAtRH(eye, target, up);
            c.projection = glm::perspectiveRH_NO(fov, aspect, nearPlane, farPlane);
            c.clipDepthRange = ClipDepthRange::MinusOneToOne;
            c.ndcYAtFirstRow = NdcYAtFirstRow::MinusOne;
            break;
        case Convention::Vulkan:
            c.view = glm::lookAtRH(eye, target, up);
            c.projection = glm::perspectiveRH_ZO(fov, aspect, nearPlane, farPlane);
            c.projection[1][1] *= -1.0;
            c.ndcYAtFirstRow = NdcYAtFirstRow::MinusOne;
            break;
        case Convention::ReversedZ:
            c.view = glm::lookAtLH(eye, target, up);
            c.projection = glm::perspectiveLH_ZO(fov, aspect, farPlane, nearPlane);
            break;
        case Convention::InfiniteFar:
            c.view = glm::lookAtRH(eye, target, up);
            c.projection = glm::infinitePerspectiveRH(fov, aspect, nearPlane);
            c.clipDepthRange = ClipDepthRange::MinusOneToOne;
            c.ndcYAtFirstRow = NdcYAtFirstRow::MinusOne;
            break;
        case Convention::ReversedInfinite: {
            c.view = glm::lookAtLH(eye, target, up);
            const double f = 1.0 / std::tan(fov / 2.0);
            c.projection = glm::dmat4(0.0);
            c.projection[0][0] = f / aspect;
            c.projection[1][1] = f;
            c.projection[2][3] = 1.0;        // w = z
            c.projection[3][2] = nearPlane;  // z_ndc = near / z
            break;
        }
        case Convention::Orthographic: {
            c.view = glm::lookAtLH(eye, target, up);
            const double hh = orthoHeight / 2.0, hw = hh * aspect;
            c.projection = glm::orthoLH_ZO(-hw, hw, -hh, hh, nearPlane, farPlane);
            c.orthographic = true;
            c.depthDirection = DepthDirection::Standard;
            break;
        }
    }
    return c;
}

}  // namespace hbao::scenes

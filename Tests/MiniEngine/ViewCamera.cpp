#include "ViewCamera.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>

namespace hbao::mini {

namespace {

// Reversed-Z perspective, right-handed, [0,1] depth: near maps to 1, far (or infinity) to 0.
glm::dmat4 ReversedPerspective(double yfov, double aspect, double nearPlane, double farPlane) {
    glm::dmat4 p =
        farPlane > 0.0 ? glm::perspectiveRH_ZO(yfov, aspect, farPlane, nearPlane) : glm::dmat4(0.0);
    if (farPlane <= 0.0) {
        const double f = 1.0 / std::tan(yfov * 0.5);
        p[0][0] = f / aspect;
        p[1][1] = f;
        p[2][3] = -1.0;
        p[3][2] = nearPlane;
    }
    p[1][1] = -p[1][1];  // Vulkan's first row is NDC y = -1
    return p;
}

}  // namespace

Projection ViewCamera::ForLibrary() const {
    Projection p;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            p.matrix.m[4 * c + r] = static_cast<float>(projection[c][r]);
    p.matrix.layout = MatrixLayout::ColumnMajor;
    p.clipDepthRange = ClipDepthRange::ZeroToOne;
    p.ndcYAtFirstRow = NdcYAtFirstRow::MinusOne;
    // An orthographic matrix cannot tell reversed from standard by itself.
    p.depthDirection = DepthDirection::Reversed;
    return p;
}

Matrix4 ViewCamera::WorldToViewForLibrary() const {
    Matrix4 m;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            m.m[4 * c + r] = static_cast<float>(view[c][r]);
    m.layout = MatrixLayout::ColumnMajor;
    return m;
}

ViewCamera LookAtCamera(const glm::dvec3& eye, const glm::dvec3& target, double yfov, double aspect,
                        double nearPlane, double farPlane) {
    const glm::dvec3 forward = glm::normalize(target - eye);
    const glm::dvec3 up =
        std::abs(forward.y) > 0.999 ? glm::dvec3(0.0, 0.0, -1.0) : glm::dvec3(0.0, 1.0, 0.0);
    return LookAtCamera(eye, target, up, yfov, aspect, nearPlane, farPlane);
}

void ClipPlanesAround(const GltfScene& scene, const glm::dvec3& eye, double* nearPlane,
                      double* farPlane) {
    const glm::dvec3 centre = (scene.boundsMin + scene.boundsMax) * 0.5;
    const double radius = std::max(glm::length(scene.boundsMax - scene.boundsMin) * 0.5, 1e-3);
    const double distance = glm::length(eye - centre);
    *nearPlane = std::max(distance - radius, radius * 1e-3) * 0.5;
    *farPlane = distance + radius * 2.0;
}

ViewCamera LookAtCamera(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up,
                        double yfov, double aspect, double nearPlane, double farPlane) {
    ViewCamera c;
    c.name = "look-at";
    const glm::dvec3 forward = glm::normalize(target - eye);
    c.view = glm::lookAtRH(eye, target, up);
    c.projection = ReversedPerspective(yfov, aspect, nearPlane, farPlane);
    c.eye = eye;
    c.forward = forward;
    return c;
}

ViewCamera FromGltf(const GltfCamera& camera, double aspect) {
    ViewCamera c;
    c.name = camera.name;
    c.view = glm::inverse(camera.cameraToWorld);
    c.eye = glm::dvec3(camera.cameraToWorld[3]);
    c.forward = -glm::dvec3(camera.cameraToWorld[2]);
    c.orthographic = camera.orthographic;
    if (camera.orthographic) {
        // Reversed: far maps to 0, near to 1. The half width follows the image's aspect so
        // pixels stay square; ymag is kept.
        const double ymag = camera.ymag, xmag = camera.ymag * aspect;
        c.projection = glm::orthoRH_ZO(-xmag, xmag, -ymag, ymag, camera.zfar, camera.znear);
        c.projection[1][1] = -c.projection[1][1];
    } else {
        c.projection = ReversedPerspective(camera.yfov, aspect, camera.znear, camera.zfar);
    }
    return c;
}

ViewCamera Jittered(const ViewCamera& camera, double dxPixels, double dyPixels, uint32_t width,
                    uint32_t height) {
    // A translation of clip space by (ox, oy) * w moves NDC by (ox, oy) for any projection.
    glm::dmat4 shift(1.0);
    shift[3][0] = 2.0 * dxPixels / width;
    shift[3][1] = 2.0 * dyPixels / height;  // NDC y grows downwards the image here
    ViewCamera c = camera;
    c.projection = shift * camera.projection;
    return c;
}

Image<double> LinearViewDepths(const Image<double>& depth, const ViewCamera& camera) {
    const glm::dmat4 clipToView = glm::inverse(camera.projection);
    Image<double> z(depth.width, depth.height, 1, std::numeric_limits<double>::infinity());
    for (uint32_t y = 0; y < depth.height; ++y) {
        for (uint32_t x = 0; x < depth.width; ++x) {
            const double d = depth.At(x, y);
            if (!(d > 0.0)) continue;  // the cleared far plane: sky
            const glm::dvec4 ndc(2.0 * (x + 0.5) / depth.width - 1.0,
                                 2.0 * (y + 0.5) / depth.height - 1.0, d, 1.0);
            const glm::dvec4 v = clipToView * ndc;
            z.At(x, y) = -v.z / v.w;
        }
    }
    return z;
}

ViewCamera AutoCamera(const GltfScene& scene, double aspect) {
    const glm::dvec3 centre = (scene.boundsMin + scene.boundsMax) * 0.5;
    const double radius = std::max(glm::length(scene.boundsMax - scene.boundsMin) * 0.5, 1e-3);
    const double yfov = glm::radians(60.0);
    // Far enough that the bounding sphere fits the narrower field of view.
    const double halfFov = std::min(yfov, 2.0 * std::atan(std::tan(yfov * 0.5) * aspect)) * 0.5;
    const double distance = radius / std::sin(halfFov);
    const glm::dvec3 direction = glm::normalize(glm::dvec3(0.35, 0.45, 1.0));
    ViewCamera c =
        LookAtCamera(centre + direction * distance, centre, yfov, aspect,
                     std::max(distance - radius, distance * 1e-3) * 0.5, distance + radius * 2.0);
    c.name = "automatic";
    return c;
}

}  // namespace hbao::mini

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

ViewCamera AutoCamera(const GltfScene& scene, double aspect, const glm::dvec3& upAxis) {
    const glm::dvec3 centre = (scene.boundsMin + scene.boundsMax) * 0.5;
    const glm::dvec3 half = (scene.boundsMax - scene.boundsMin) * 0.5;
    const double radius = std::max(glm::length(half), 1e-3);
    const glm::dvec3 up = glm::normalize(upAxis);
    // Two horizontal axes; the scene is seen across the narrower one, so its broad side faces
    // the camera: a long wall from the front, not end-on.
    glm::dvec3 across = glm::normalize(
        glm::cross(up, std::abs(up.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
    glm::dvec3 along = glm::cross(across, up);
    const auto extent = [&half](const glm::dvec3& axis) {
        return std::abs(half.x * axis.x) + std::abs(half.y * axis.y) + std::abs(half.z * axis.z);
    };
    if (extent(across) > extent(along)) std::swap(across, along);
    // From the front: glTF's assets face +Z; a Z-up scene's front is taken to face -Y, as in the
    // Z-up modelling tools' front view. Where the axis seen across is neither, its larger
    // component is made positive.
    const glm::dvec3 front =
        std::abs(up.z) > 0.9 ? glm::dvec3(0.0, -1.0, 0.0) : glm::dvec3(0.0, 0.0, 1.0);
    const double facing = glm::dot(across, front);
    const auto largest = [](const glm::dvec3& v) {
        const glm::dvec3 a = glm::abs(v);
        return a.x >= a.y && a.x >= a.z ? v.x : a.y >= a.z ? v.y : v.z;
    };
    if (facing < -1e-6 || (std::abs(facing) <= 1e-6 && largest(across) < 0.0)) across = -across;
    // A three-quarter view: 30 degrees round from the broad side's normal, 30 degrees above.
    const double azimuth = glm::radians(30.0), elevation = glm::radians(30.0);
    const glm::dvec3 toEye = glm::normalize(
        std::cos(elevation) * (std::cos(azimuth) * across + std::sin(azimuth) * along) +
        std::sin(elevation) * up);
    const glm::dvec3 forward = -toEye;
    const glm::dvec3 right = glm::normalize(glm::cross(forward, up));
    const glm::dvec3 cameraUp = glm::cross(right, forward);
    // Back from the centre until every vertex is inside 90 % of the frame: a vertex at (x, y)
    // across the view and f along it, from the centre, is inside at distance D when
    // D + f >= |x| / (tan(fovx/2) * 0.9) and D + f >= |y| / (tan(fovy/2) * 0.9).
    const double yfov = glm::radians(60.0), fill = 0.9;
    const double tanY = std::tan(yfov * 0.5) * fill, tanX = std::tan(yfov * 0.5) * aspect * fill;
    double distance = 1e-3 * radius;  // the least, for an empty or point-like scene
    for (const GltfVertex& v : scene.vertices) {
        const glm::dvec3 p = glm::dvec3(v.position[0], v.position[1], v.position[2]) - centre;
        const double needed =
            std::max(std::abs(glm::dot(p, right)) / tanX, std::abs(glm::dot(p, cameraUp)) / tanY) -
            glm::dot(p, forward);
        distance = std::max(distance, needed);
    }
    const glm::dvec3 eye = centre + toEye * distance;
    double nearPlane = 0.0, farPlane = 0.0;
    ClipPlanesAround(scene, eye, &nearPlane, &farPlane);
    ViewCamera c = LookAtCamera(eye, centre, up, yfov, aspect, nearPlane, farPlane);
    c.name = "automatic";
    return c;
}

}  // namespace hbao::mini

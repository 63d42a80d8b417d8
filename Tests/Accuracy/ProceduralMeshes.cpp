#include "ProceduralMeshes.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <numbers>

namespace hbao::accuracy {

namespace {

struct Builder {
    mini::GltfScene scene;
    bool first = true;

    void Vertex(const glm::dvec3& p, const glm::dvec3& n) {
        mini::GltfVertex v{};
        for (int i = 0; i < 3; ++i) {
            v.position[i] = static_cast<float>(p[i]);
            v.normal[i] = static_cast<float>(n[i]);
        }
        scene.vertices.push_back(v);
        if (first) scene.boundsMin = scene.boundsMax = p;
        first = false;
        scene.boundsMin = glm::min(scene.boundsMin, p);
        scene.boundsMax = glm::max(scene.boundsMax, p);
    }
    void BeginDraw(const char* name, float grey) {
        mini::GltfDraw d;
        d.firstIndex = static_cast<uint32_t>(scene.indices.size());
        d.baseColor[0] = d.baseColor[1] = d.baseColor[2] = grey;
        d.nodeName = name;
        scene.draws.push_back(d);
    }
    void EndDraw() {
        scene.draws.back().indexCount =
            static_cast<uint32_t>(scene.indices.size()) - scene.draws.back().firstIndex;
    }
    void Quad(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
        const glm::dvec3 n = glm::normalize(glm::cross(b - a, d - a));
        const auto base = static_cast<uint32_t>(scene.vertices.size());
        for (const glm::dvec3& p : {a, b, c, d})
            Vertex(p, n);
        for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u})
            scene.indices.push_back(base + i);
    }
    void Box(const glm::dvec3& lo, const glm::dvec3& hi) {
        const glm::dvec3 p[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z},
                                 {lo.x, hi.y, lo.z}, {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z},
                                 {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
        Quad(p[0], p[3], p[2], p[1]);  // -z
        Quad(p[4], p[5], p[6], p[7]);  // +z
        Quad(p[0], p[4], p[7], p[3]);  // -x
        Quad(p[1], p[2], p[6], p[5]);  // +x
        Quad(p[3], p[7], p[6], p[2]);  // +y
        Quad(p[0], p[1], p[5], p[4]);  // -y
    }
    void Sphere(const glm::dvec3& c, double r, int rings = 24, int segments = 48) {
        const auto base = static_cast<uint32_t>(scene.vertices.size());
        for (int i = 0; i <= rings; ++i) {
            const double theta = std::numbers::pi * i / rings;
            for (int j = 0; j <= segments; ++j) {
                const double phi = 2.0 * std::numbers::pi * j / segments;
                const glm::dvec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                                   std::sin(theta) * std::sin(phi));
                Vertex(c + r * n, n);
            }
        }
        const auto stride = static_cast<uint32_t>(segments + 1);
        for (uint32_t i = 0; i < uint32_t(rings); ++i) {
            for (uint32_t j = 0; j < uint32_t(segments); ++j) {
                const uint32_t a = base + i * stride + j, b = a + stride;
                for (uint32_t k : {a, b, a + 1, a + 1, b, b + 1})
                    scene.indices.push_back(k);
            }
        }
    }
    void Camera(const char* name, const glm::dvec3& eye, const glm::dvec3& target) {
        mini::GltfCamera c;
        c.name = name;
        const glm::dvec3 back = glm::normalize(eye - target);
        const glm::dvec3 right = glm::normalize(glm::cross(glm::dvec3(0, 1, 0), back));
        const glm::dvec3 up = glm::cross(back, right);
        c.cameraToWorld = glm::dmat4(glm::dvec4(right, 0), glm::dvec4(up, 0), glm::dvec4(back, 0),
                                     glm::dvec4(eye, 1));
        c.yfov = 60.0 * std::numbers::pi / 180.0;
        c.znear = 0.05;
        c.zfar = 100.0;
        scene.cameras.push_back(c);
    }
};

}  // namespace

mini::GltfScene SpheresByAWall() {
    Builder b;
    b.BeginDraw("floor", 0.7f);
    b.Quad({-8, 0, -8}, {-8, 0, 4}, {8, 0, 4}, {8, 0, -8});
    b.EndDraw();
    b.BeginDraw("wall", 0.8f);
    b.Quad({-8, 0, 4}, {-8, 4, 4}, {8, 4, 4}, {8, 0, 4});
    b.EndDraw();
    b.BeginDraw("spheres", 0.6f);
    const double radii[] = {0.25, 0.5, 0.8, 0.4, 0.6};
    const double gaps[] = {0.05, 0.3, 0.0, 1.2, 0.6};
    for (int i = 0; i < 5; ++i)
        b.Sphere({-4.0 + 2.0 * i, radii[i], 4.0 - radii[i] - gaps[i]}, radii[i]);
    b.EndDraw();
    b.Camera("front", {0.5, 2.2, -3.0}, {0.0, 0.6, 3.5});
    return b.scene;
}

mini::GltfScene BoxField() {
    Builder b;
    b.BeginDraw("floor", 0.7f);
    b.Quad({-10, 0, -10}, {-10, 0, 10}, {10, 0, 10}, {10, 0, -10});
    b.EndDraw();
    b.BeginDraw("boxes", 0.6f);
    uint32_t state = 12345u;
    const auto next = [&state]() {
        state = state * 1664525u + 1013904223u;
        return double(state >> 8) / double(1u << 24);
    };
    for (int i = 0; i < 9; ++i) {
        for (int j = 0; j < 9; ++j) {
            const double x = -6.0 + 1.5 * i, z = -6.0 + 1.5 * j, height = 0.3 + 1.7 * next();
            b.Box({x, 0.0, z}, {x + 1.1, height, z + 1.1});
        }
    }
    b.EndDraw();
    b.Camera("above", {-7.5, 5.0, -9.0}, {0.0, 0.0, 0.0});
    return b.scene;
}

}  // namespace hbao::accuracy

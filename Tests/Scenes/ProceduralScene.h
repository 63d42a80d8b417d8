// Procedural scenes rendered by exact ray casting on the CPU: boxes, spheres and planes, seen by a
// camera in any projection convention. The result is what an engine's depth pre-pass would give
// (hardware depth in the chosen convention, or view depths), plus world normals and a second
// depth layer, so the reference and the backends are tested without a rasteriser.
#pragma once

#include <hbao/HBAO.h>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "Reference/Image.h"

namespace hbao::scenes {

struct Primitive {
    enum class Kind { Box, Sphere, Plane };
    Kind kind = Kind::Box;
    glm::dvec3 a{0.0};    // Box: min corner; Sphere: centre; Plane: a point on it
    glm::dvec3 b{0.0};    // Box: max corner; Plane: normal (towards the side that is seen)
    double radius = 0.0;  // Sphere
    // Foreground primitives are left out of the second depth layer (the halo test of dual layer).
    bool foreground = false;
};

struct Scene {
    std::string name;
    std::vector<Primitive> primitives;
};

// A camera: world-to-view and projection matrices as an application would build them (GLM,
// column vectors), with the conventions the library needs to read its depth buffer.
struct Camera {
    glm::dmat4 view{1.0};
    glm::dmat4 projection{1.0};
    ClipDepthRange clipDepthRange = ClipDepthRange::ZeroToOne;
    NdcYAtFirstRow ndcYAtFirstRow = NdcYAtFirstRow::PlusOne;
    DepthDirection depthDirection = DepthDirection::Auto;
    bool orthographic = false;
};

// The projection as the library takes it, in the given memory layout.
Projection ToProjection(const Camera& camera, MatrixLayout layout = MatrixLayout::ColumnMajor);
Matrix4 ToMatrix4(const glm::dmat4& matrix, MatrixLayout layout = MatrixLayout::ColumnMajor);

struct RenderedScene {
    reference::Image<float> hardwareDepth;        // [depthMin, depthMax], far/sky = far value
    reference::Image<float> viewDepth;            // canonical view depth; sky = +inf
    reference::Image<float> secondHardwareDepth;  // without foreground primitives
    reference::Image<float> secondViewDepth;
    reference::Image<reference::Float4> worldNormals;  // n * 0.5 + 0.5 (decode scale 2, bias -1)
    reference::Image<uint8_t> hit;                     // 1 where there is geometry (not sky)
};

struct RenderOptions {
    uint32_t width = 64;
    uint32_t height = 64;
    uint32_t sampleCount = 1;  // samples 1.. are filled with a wrong depth on purpose
    float depthMin = 0.0f;     // viewport depth range the depth buffer is written with
    float depthMax = 1.0f;
};

RenderedScene Render(const Scene& scene, const Camera& camera, const RenderOptions& options);

// Scenes used by the tests and the main job.
Scene FlatFloor();                  // one infinite plane y = 0
Scene Crease(double angleDegrees);  // a floor and a wall meeting at the given angle along z
Scene Courtyard();                  // floor, walls, columns, steps, boxes, a railing, a figure
Scene FigureBeforeWall();           // a low foreground box before a wall-floor crease

// A camera looking from eye at target with a vertical field of view, in the given convention.
enum class Convention {
    D3D,          // left-handed, depth [0,1], NDC +y at the first row
    GL,           // right-handed, depth [-1,1], NDC -y at the first row
    Vulkan,       // right-handed, depth [0,1], y flipped in the matrix, NDC -y at first row
    ReversedZ,    // D3D with near and far swapped
    InfiniteFar,  // GL with an infinite far plane
    ReversedInfinite,
    Orthographic,  // D3D orthographic, standard depth
};
Camera LookAt(Convention convention, const glm::dvec3& eye, const glm::dvec3& target,
              double fovYDegrees, double aspect, double nearPlane, double farPlane,
              double orthoHeight = 10.0, const glm::dvec3& up = {0.0, 1.0, 0.0});

}  // namespace hbao::scenes

// The camera a frame is rendered with: world-to-view and projection matrices as the renderer uses
// them (Vulkan clip space: y flipped in the projection, reversed-Z as engines use with D32), and
// the description of that projection HBAO+ needs to read the depth buffer.
#pragma once

#include <hbao/Inputs.h>

#include <cstdint>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <string>

#include "GltfScene.h"
#include "Image.h"

namespace hbao::mini {

struct ViewCamera {
    std::string name;
    // Where it comes from, for messages: "glTF camera C of node N" or "the automatic camera",
    // with the --camera choice that picked it.
    std::string source;
    glm::dmat4 view{1.0};        // world to view, right-handed, looking down -Z
    glm::dmat4 projection{1.0};  // reversed-Z, [0,1] depth, NDC y = -1 on the first row
    bool orthographic = false;
    glm::dvec3 eye{0.0};
    glm::dvec3 forward{0.0, 0.0, -1.0};

    Projection ForLibrary() const;
    // The world-to-view matrix as the library's NormalDesc::worldToView takes it.
    Matrix4 WorldToViewForLibrary() const;
};

// Perspective look-at camera; farPlane 0 gives an infinite far plane. Without an up vector: +Y,
// or -Z when looking straight up or down.
ViewCamera LookAtCamera(const glm::dvec3& eye, const glm::dvec3& target, double yfovRadians,
                        double aspect, double nearPlane, double farPlane);
ViewCamera LookAtCamera(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up,
                        double yfovRadians, double aspect, double nearPlane, double farPlane);
// The near and far planes of a camera at eye looking at the scene: the whole bounding sphere
// between them (a near plane of a thousandth of the radius from inside it).
void ClipPlanesAround(const GltfScene& scene, const glm::dvec3& eye, double* nearPlane,
                      double* farPlane);
// A camera of the file. The file's aspect ratio, when it has one, is ignored in favour of the
// image's: the image size comes from the command line.
ViewCamera FromGltf(const GltfCamera& camera, double aspect);
// The same camera with its image shifted by a sub-pixel (or any) offset, as a temporal
// anti-aliasing jitter does: +dx moves the image right, +dy down, in pixels of a width x height
// image. The library reads such off-centre projections like any other.
ViewCamera Jittered(const ViewCamera& camera, double dxPixels, double dyPixels, uint32_t width,
                    uint32_t height);
// Linear view depths (positive, world units) from the camera's reversed-Z depth buffer; the
// cleared far plane (0) gives +infinity.
Image<double> LinearViewDepths(const Image<double>& depth, const ViewCamera& camera);
// Frames the scene at a 60-degree field of view, from 30 degrees above the horizontal plane of
// upAxis and 30 degrees round from the normal of its bounds' broader upright side, as close as
// keeps every vertex inside 90 % of the frame (one vertex on that edge). glTF is +Y up; a scene
// converted from a Z-up format without a root rotation lies on its back from +Y, and --up 0,0,1
// frames it upright.
ViewCamera AutoCamera(const GltfScene& scene, double aspect,
                      const glm::dvec3& upAxis = glm::dvec3(0.0, 1.0, 0.0));

}  // namespace hbao::mini

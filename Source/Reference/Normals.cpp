// ReconstructNormals and DecodeNormals: view-space normals in the canonical space.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "Reference/Passes.h"

namespace hbao::reference {
namespace {

// Used where no normal can be made (no usable neighbour on an axis, a degenerate cross product,
// a zero input normal): facing the camera along the view axis.
const glm::dvec3 kFallbackNormal(0.0, 0.0, -1.0);

// The difference along one axis: the shorter of the two one-sided differences (so a depth
// discontinuity on one side does not bend the normal), or the only usable one. The backward one
constexpr double kEdgeOn = 1e-4;  // |cos| between the normal and the view ray
bool AxisDifference(const core::FrameSetup& setup, const Image<double>& viewDepth, int x, int y,
                    int dx, int dy, const glm::dvec3& centre, glm::dvec3* difference) {
    bool haveForward = false, haveBackward = false;
    glm::dvec3 forward, backward;
    const int fx = x + dx, fy = y + dy, bx = x - dx, by = y - dy;
    const auto inside = [&](int px, int py) {
        return px >= 0 && py >= 0 && px < static_cast<int>(setup.width) &&
               py < static_cast<int>(setup.height);
    };
    if (inside(fx, fy) && !IsSky(viewDepth.At(fx, fy))) {
        forward = ViewPosition(setup, fx, fy, viewDepth.At(fx, fy)) - centre;
        haveForward = true;
    }
    if (inside(bx, by) && !IsSky(viewDepth.At(bx, by))) {
        backward = centre - ViewPosition(setup, bx, by, viewDepth.At(bx, by));
        haveBackward = true;
    }
    if (haveForward && haveBackward) {
        *difference =
            glm::dot(backward, backward) < glm::dot(forward, forward) ? backward : forward;
    } else if (haveForward || haveBackward) {
        *difference = haveForward ? forward : backward;
    } else {
        return false;
    }
    return true;
}

}  // namespace

Image<glm::dvec3> ReconstructNormals(const core::FrameSetup& setup,
                                     const Image<double>& viewDepth) {
    Image<glm::dvec3> out(setup.width, setup.height, 1, kFallbackNormal);
    for (int y = 0; y < static_cast<int>(setup.height); ++y) {
        for (int x = 0; x < static_cast<int>(setup.width); ++x) {
            const double z = viewDepth.At(x, y);
            if (IsSky(z)) continue;
            const glm::dvec3 centre = ViewPosition(setup, x, y, z);
            glm::dvec3 ddx, ddy;
            if (!AxisDifference(setup, viewDepth, x, y, 1, 0, centre, &ddx) ||
                !AxisDifference(setup, viewDepth, x, y, 0, 1, centre, &ddy)) {
                continue;
            }
            glm::dvec3 n = glm::cross(ddx, ddy);
            const double length = glm::length(n);
            if (!(length > 0.0)) continue;
            n /= length;
            // Face the camera: against the view ray (perspective) or the view axis
            // (orthographic). The canonical frame may be mirrored, so no fixed winding works.
            // A surface seen edge-on has no front: there (within kEdgeOn) the normal points up,
            // or right when horizontal, so that float and double agree.
            const glm::dvec3 viewRay =
                setup.projection.orthographic ? glm::dvec3(0.0, 0.0, 1.0) : centre;
            const double facing = glm::dot(n, viewRay);
            if (std::abs(facing) <= kEdgeOn * glm::length(viewRay)) {
                if (n.y < 0.0 || (n.y == 0.0 && n.x < 0.0)) n = -n;
            } else if (facing > 0.0) {
                n = -n;
            }
            out.At(x, y) = n;
        }
    }
    return out;
}

Image<glm::dvec3> DecodeNormals(const core::FrameSetup& setup, const Image<Float4>& normalTexture) {
    Image<glm::dvec3> out(setup.width, setup.height, 1, kFallbackNormal);
    for (uint32_t y = 0; y < setup.height; ++y) {
        for (uint32_t x = 0; x < setup.width; ++x) {
            const Float4& t = normalTexture.At(setup.viewportX + x, setup.viewportY + y, 0);
            const double in[3] = {t.r * setup.normalDecodeScale + setup.normalDecodeBias,
                                  t.g * setup.normalDecodeScale + setup.normalDecodeBias,
                                  t.b * setup.normalDecodeScale + setup.normalDecodeBias};
            glm::dvec3 n(0.0);
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c)
                    n[r] += setup.normalMatrix[r][c] * in[c];
            const double length = glm::length(n);
            if (length > 0.0 && std::isfinite(length)) out.At(x, y) = n / length;
        }
    }
    return out;
}

}  // namespace hbao::reference

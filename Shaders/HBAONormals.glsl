// Normal reconstruction from full-resolution view depths, shared by CoarseAO (which rebuilds the
// normal of each pixel it shades, so no normal target is written) and the normals debug view.
// Per axis the shorter one-sided difference (a depth edge on one side does not bend the normal);
// neighbours off the image or in the sky are not used; the normal faces the camera, and a surface
// seen edge-on points up (or right). Where no normal can be made it faces the camera along the
// view axis. The same rules as Source/Reference/Normals.cpp.
#ifndef HBAO_NORMALS_GLSL
#define HBAO_NORMALS_GLSL

#include "HBAOCommon.glsl"

// Where a neighbour's view depth comes from: the full-resolution target, unless the includer reads
// its group's depths from shared memory (it then defines this before including).
#ifndef HBAO_NORMAL_DEPTH
#define HBAO_NORMAL_DEPTH(viewDepth, p) texelFetch(viewDepth, ivec3(p, 0), 0).r
#endif

bool hbaoNeighbour(sampler2DArray viewDepth, ivec2 p, out vec3 position) {
    position = vec3(0.0);
    if (any(lessThan(p, ivec2(0))) || any(greaterThanEqual(p, hbaoFullSize()))) return false;
    float z = HBAO_NORMAL_DEPTH(viewDepth, p);
    if (hbaoIsSky(z)) return false;
    position = hbaoViewPosition(p, z);
    return true;
}

bool hbaoAxisDifference(sampler2DArray viewDepth, ivec2 p, ivec2 axis, vec3 centre,
                        out vec3 difference) {
    vec3 forward, backward;
    bool haveForward = hbaoNeighbour(viewDepth, p + axis, forward);
    bool haveBackward = hbaoNeighbour(viewDepth, p - axis, backward);
    vec3 f = forward - centre, b = centre - backward;
    difference = f;
    if (haveForward && haveBackward) {
        difference = dot(b, b) < dot(f, f) ? b : f;
    } else if (haveBackward) {
        difference = b;
    }
    return haveForward || haveBackward;
}

vec3 hbaoReconstructNormal(sampler2DArray viewDepth, ivec2 p, float z) {
    vec3 n = vec3(0.0, 0.0, -1.0);
    if (hbaoIsSky(z)) return n;
    vec3 centre = hbaoViewPosition(p, z);
    vec3 ddx, ddy;
    if (hbaoAxisDifference(viewDepth, p, ivec2(1, 0), centre, ddx) &&
        hbaoAxisDifference(viewDepth, p, ivec2(0, 1), centre, ddy)) {
        vec3 c = cross(ddx, ddy);
        float len = length(c);
        if (len > 0.0) {
            c /= len;
            vec3 viewRay = HBAO_ORTHOGRAPHIC ? vec3(0.0, 0.0, 1.0) : centre;
            float facing = dot(c, viewRay);
            if (abs(facing) <= 1.0e-4 * length(viewRay)) {
                n = (c.y < 0.0 || (c.y == 0.0 && c.x < 0.0)) ? -c : c;
            } else {
                n = facing > 0.0 ? -c : c;
            }
        }
    }
    return n;
}

#endif

// ReconstructNormals: per axis the shorter one-sided difference (a depth edge on one side does
// not bend the normal); neighbours off the image or in the sky are not used; the normal faces the
// camera. Where no normal can be made it faces the camera along the view axis.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "HBAOCommon.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 4) uniform sampler2DArray viewDepth;
layout(set = 0, binding = 6) uniform writeonly image2D normals;

bool hbaoNeighbour(ivec2 p, out vec3 position) {
    position = vec3(0.0);
    if (any(lessThan(p, ivec2(0))) || any(greaterThanEqual(p, hbaoFullSize()))) return false;
    float z = texelFetch(viewDepth, ivec3(p, 0), 0).r;
    if (hbaoIsSky(z)) return false;
    position = hbaoViewPosition(p, z);
    return true;
}

bool hbaoAxisDifference(ivec2 p, ivec2 axis, vec3 centre, out vec3 difference) {
    vec3 forward, backward;
    bool haveForward = hbaoNeighbour(p + axis, forward);
    bool haveBackward = hbaoNeighbour(p - axis, backward);
    vec3 f = forward - centre, b = centre - backward;
    difference = f;
    if (haveForward && haveBackward) {
        difference = dot(b, b) < dot(f, f) ? b : f;
    } else if (haveBackward) {
        difference = b;
    }
    return haveForward || haveBackward;
}

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, hbaoFullSize()))) return;
    vec3 n = vec3(0.0, 0.0, -1.0);
    float z = texelFetch(viewDepth, ivec3(p, 0), 0).r;
    if (!hbaoIsSky(z)) {
        vec3 centre = hbaoViewPosition(p, z);
        vec3 ddx, ddy;
        if (hbaoAxisDifference(p, ivec2(1, 0), centre, ddx) &&
            hbaoAxisDifference(p, ivec2(0, 1), centre, ddy)) {
            vec3 c = cross(ddx, ddy);
            float len = length(c);
            if (len > 0.0) {
                c /= len;
                vec3 viewRay = HBAO_ORTHOGRAPHIC ? vec3(0.0, 0.0, 1.0) : centre;
                float facing = dot(c, viewRay);
                // Seen edge-on: up (or right), as in the reference.
                if (abs(facing) <= 1.0e-4 * length(viewRay)) {
                    n = (c.y < 0.0 || (c.y == 0.0 && c.x < 0.0)) ? -c : c;
                } else {
                    n = facing > 0.0 ? -c : c;
                }
            }
        }
    }
    imageStore(normals, p, vec4(n, 0.0));
}

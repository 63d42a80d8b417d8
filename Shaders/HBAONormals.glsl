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
// its group's depths from shared memory (it then defines this before including, and with it
// HBAO_NORMAL_SOURCE_TYPE, the type of the functions' viewDepth parameter, which it then ignores).
#ifndef HBAO_NORMAL_DEPTH
#define HBAO_NORMAL_DEPTH(viewDepth, p) texelFetch(viewDepth, ivec3(p, 0), 0).r
#endif
#ifndef HBAO_NORMAL_SOURCE_TYPE
#define HBAO_NORMAL_SOURCE_TYPE sampler2DArray
#endif

// The difference of two view positions one pixel apart along an axis whose view-XY step (the
// change of uv * uvToViewScale over a pixel) is `axisStep`, from the depths alone: the position of
// pixel p at depth z is (xy(p) * k, z), k = z (perspective) or 1 (orthographic), so
// P(p + e) - P(p) = (xy * (k' - k) + axisStep * k', z' - z) for the pixel whose xy is given and
// the depth difference z' - z. Exact differences, where subtracting two rebuilt positions cancels.
vec3 hbaoPixelDifference(vec2 xy, vec2 axisStep, float dz, float otherZ) {
    vec2 d = HBAO_ORTHOGRAPHIC ? axisStep : xy * dz + axisStep * otherZ;
    return vec3(d, dz);
}

// The difference along one axis from the depths of the neighbours after and before p on it (each
// the clamped pixel's where that neighbour is off the image): the shorter of the two one-sided
// differences, or the only usable one (a neighbour off the image or in the sky is not used).
// False when neither is.
bool hbaoAxisDifferenceOf(float zf, float zb, ivec2 p, ivec2 axis, vec2 xy, vec2 axisStep, float z,
                          out vec3 difference) {
    bool haveForward = all(lessThan(p + axis, hbaoFullSize()));
    bool haveBackward = all(greaterThanEqual(p - axis, ivec2(0)));
    haveForward = haveForward && !hbaoIsSky(zf);
    haveBackward = haveBackward && !hbaoIsSky(zb);
    // Forward: P(p + e) - P(p), taken at p's xy; backward: P(p) - P(p - e) = at p's xy as well,
    // since xy(p - e) * (k - kb) + axisStep * k = xy(p) * (k - kb) + axisStep * kb.
    vec3 f = hbaoPixelDifference(xy, axisStep, zf - z, zf);
    vec3 b = hbaoPixelDifference(xy, axisStep, z - zb, zb);
    difference = (haveForward && haveBackward) ? (dot(b, b) < dot(f, f) ? b : f)
                                               : (haveBackward ? b : f);
    return haveForward || haveBackward;
}

// The normal of pixel p at view depth z from its four neighbours' depths (right, left, below,
// above; each the clamped pixel's where the neighbour is off the image).
vec3 hbaoNormalFromNeighbours(ivec2 p, float z, float right, float left, float below, float above) {
    vec3 n = vec3(0.0, 0.0, -1.0);
    if (hbaoIsSky(z)) return n;
    vec2 step = hbao.invFullSize * hbao.uvToViewScale;
    vec2 xy = (vec2(p) + 0.5) * step + hbao.uvToViewOffset;
    vec3 ddx, ddy;
    if (hbaoAxisDifferenceOf(right, left, p, ivec2(1, 0), xy, vec2(step.x, 0.0), z, ddx) &&
        hbaoAxisDifferenceOf(below, above, p, ivec2(0, 1), xy, vec2(0.0, step.y), z, ddy)) {
        vec3 c = cross(ddx, ddy);
        float length2 = dot(c, c);
        if (length2 > 0.0) {
            c *= inversesqrt(length2);
            // The view ray (perspective: the centre's position over its depth, z > 0, so the same
            // direction) or the view axis (orthographic). Edge-on when |cos| <= 1e-4, tested on the
            // squares, which needs no square root.
            vec3 viewRay = HBAO_ORTHOGRAPHIC ? vec3(0.0, 0.0, 1.0) : vec3(xy, 1.0);
            float facing = dot(c, viewRay);
            bool edgeOn = facing * facing <= 1.0e-8 * dot(viewRay, viewRay);
            bool flip = edgeOn ? (c.y < 0.0 || (c.y == 0.0 && c.x < 0.0)) : facing > 0.0;
            n = flip ? -c : c;
        }
    }
    return n;
}

// The neighbours are fetched unconditionally, clamped to the image, then discarded if off it.
vec3 hbaoReconstructNormal(HBAO_NORMAL_SOURCE_TYPE viewDepth, ivec2 p, float z) {
    ivec2 last = hbaoFullSize() - 1;
    return hbaoNormalFromNeighbours(p, z,
                                    HBAO_NORMAL_DEPTH(viewDepth, min(p + ivec2(1, 0), last)),
                                    HBAO_NORMAL_DEPTH(viewDepth, max(p - ivec2(1, 0), ivec2(0))),
                                    HBAO_NORMAL_DEPTH(viewDepth, min(p + ivec2(0, 1), last)),
                                    HBAO_NORMAL_DEPTH(viewDepth, max(p - ivec2(0, 1), ivec2(0))));
}

#if __VERSION__ >= 400
// The same normal from two gathers of the full-resolution depths, whose sampler clamps to the
// edge as the fetches above clamp: the 2x2 texels whose shared corner is p's bottom-right corner
// hold p (w), its right (z) and below (x) neighbours; those around its top-left corner its left
// (x) and above (z) neighbours and p again (y), the FP32 centre depth the normal is made at. Two
// texture instructions instead of five fetches. A corner lies half a texel from every texel
// centre, so the texels a gather picks there do not depend on the sampler's sub-texel precision.
vec3 hbaoReconstructNormalGathered(sampler2DArray viewDepth, ivec2 p) {
    vec2 texel = 1.0 / vec2(hbaoFullSize());
    vec4 after = textureGather(viewDepth, vec3((vec2(p) + 1.0) * texel, 0.0));
    vec4 before = textureGather(viewDepth, vec3(vec2(p) * texel, 0.0));
    return hbaoNormalFromNeighbours(p, before.y, after.z, before.x, after.x, before.z);
}
#endif

// Profiling trials only (Tests/Benchmarks/PassProfile): each slice texel's normal, packed
// octahedrally in two 16-bit snorms, in a buffer in slice order.
#if defined(HBAO_PROFILE_SLICE_NORMALS) || defined(HBAO_PROFILE_WRITE_SLICE_NORMALS) || \
    defined(HBAO_PROFILE_LINEARIZE_SLICE_NORMALS)
layout(std430, set = 0, binding = HBAO_SLOT_COUNT + 1) buffer SliceNormals {
    uint sliceNormalWords[];
};
uint hbaoSliceTexelIndex(ivec2 q, int slice) {
    uvec2 size = uvec2(hbao.quarterSize);
    return (uint(slice) * size.y + uint(q.y)) * size.x + uint(q.x);
}
vec2 hbaoSignNotZero(vec2 v) { return vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0); }
uint hbaoPackNormal(vec3 n) {
    n /= abs(n.x) + abs(n.y) + abs(n.z);
    return packSnorm2x16(n.z >= 0.0 ? n.xy : (1.0 - abs(n.yx)) * hbaoSignNotZero(n.xy));
}
vec3 hbaoUnpackNormal(uint word) {
    vec2 e = unpackSnorm2x16(word);
    vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    if (n.z < 0.0) n.xy = (1.0 - abs(n.yx)) * hbaoSignNotZero(n.xy);
    return normalize(n);
}
#endif

#endif

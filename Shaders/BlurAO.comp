// BlurX / BlurY / BlurXY: the cross-bilateral blur along HBAO_BLUR_AXIS, or along both in one pass
// (HBAO_BLUR_AXIS 2, compute only). The r = 1 tap on each side gives the depth slope there, so
// sloped surfaces are not treated as edges; sky taps get no weight. The second axis applies the
// power exponent and writes the output.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "HBAOOutput.glsl"

// Profiling variants, compiled only by Tests/Benchmarks/PassProfile: HBAO_PROFILE_CONSTANT_BLUR_DEPTH
// takes every tap's depth as the centre's (one depth fetch), HBAO_PROFILE_CONSTANT_BLUR_AO makes
// every tap's AO from its position instead of fetching it (in the fused pass: the tile's loads),
// HBAO_PROFILE_CHEAP_BLUR_WEIGHT gives the fused pass's taps a weight without exp2, and
// HBAO_PROFILE_FUSED_BLUR runs the fused pass whatever the switches say (the profile times it
// against BlurY's switches).

layout(HBAO_SAMPLED(BLURRED_X)) uniform sampler2D blurredX;  // read by BlurY
layout(HBAO_SAMPLED(SLICE_AO)) uniform sampler2DArray sliceAO;  // read by BlurX
layout(HBAO_SAMPLED(VIEW_DEPTH)) uniform sampler2DArray viewDepth;
#ifndef HBAO_FRAGMENT
// The blur's groups (HBAOShared.h says why their shape), unless a profiling candidate
// (HBAO_PROFILE_FUSED_GROUP_X / _Y, with HBAO_PROFILE_FUSED_STRIDE for the tile's row pitch) asks
// for another one.
#ifdef HBAO_PROFILE_FUSED_GROUP_X
#define HBAO_FUSED_GROUP_X HBAO_PROFILE_FUSED_GROUP_X
#define HBAO_FUSED_GROUP_Y HBAO_PROFILE_FUSED_GROUP_Y
#else
#define HBAO_FUSED_GROUP_X HBAO_BLUR_GROUP_X
#define HBAO_FUSED_GROUP_Y HBAO_BLUR_GROUP_Y
#endif
layout(local_size_x = HBAO_FUSED_GROUP_X, local_size_y = HBAO_FUSED_GROUP_Y) in;
layout(HBAO_STORAGE(BLURRED_X_OUT)) uniform writeonly image2D blurredXOut;  // BlurX's result
layout(HBAO_STORAGE(FINAL_AO_OUT)) uniform writeonly image2D finalAOOut;  // BlurY's, for a composite
layout(std430, HBAO_TILE_BUFFER) readonly buffer TileRanges { uint tileRange[]; };
#endif

// Every AO value the blurred result depends on lies in an unoccluded tile: all of it is exactly 1,
// and so is the weighted mean. Along x that is the taps within the radius; along y the taps read
// the x-blurred AO, which itself reaches the radius across, so the whole square of the radius
// counts. The blur radius is under the tile size, so the square's four corners name every tile
// it touches.
bool hbaoBlurSkippable(ivec2 p, ivec2 axis) {
#ifdef HBAO_FRAGMENT
    return false;  // no tile classification on the fragment path
#else
    ivec2 reach = HBAO_BLUR_RADIUS * (axis.x == 1 ? axis : ivec2(1, 1));
    bool skippable = hbaoTileUnoccluded(tileRange[hbaoTileIndex(p - reach)]) &&
                     hbaoTileUnoccluded(tileRange[hbaoTileIndex(p + reach)]);
    if (reach.y == 0) return skippable;  // along x the two ends are every tile
    return skippable &&
           hbaoTileUnoccluded(tileRange[hbaoTileIndex(p + ivec2(reach.x, -reach.y))]) &&
           hbaoTileUnoccluded(tileRange[hbaoTileIndex(p + ivec2(-reach.x, reach.y))]);
#endif
}

// BlurX reinterleaves as it reads: pixel (x, y) is texel (x/4, y/4) of slice (x%4) + 4 (y%4).
float hbaoAOAt(ivec2 t) {
#ifdef HBAO_PROFILE_CONSTANT_BLUR_AO
    return 0.5 + 1.0e-3 * float(t.x - t.y);
#endif
    if (HBAO_BLUR_AXIS == 0) return texelFetch(sliceAO, ivec3(t >> 2, (t.x & 3) + 4 * (t.y & 3)), 0).r;
    return texelFetch(blurredX, t, 0).r;
}

// A weighted mean of AO values in [0, 1]. GPUs divide through an approximate reciprocal, so the
// mean of taps that are all 1 can come out a step above 1: it is held to 1.
float hbaoWeightedMean(float total, float weights) { return min(total / weights, 1.0); }

// The compute passes give a sky tap no weight by arithmetic instead of a test a tap: a sky depth
// is +infinity, so with a sharpness above 0 the tap's delta is infinite and its weight
// exp2(-infinity) = 0 adds exactly nothing (its AO is a finite 1). A sharpness of 0 is raised to
// the smallest normal float for that: every finite depth difference times it squares to under
// half an ulp of the distance term (or flushes to 0), so finite taps weigh what they weigh at 0.
// On an H100 the test a tap cost 10 % of the fused pass (pass_profile.md, ninth round). The
// fragment path, for GL 3.x drivers that need not keep infinities, tests each tap.
#ifdef HBAO_FRAGMENT
#define HBAO_TEST_SKY_TAPS true
#else
#define HBAO_TEST_SKY_TAPS false
#endif
float hbaoSharpnessAt(float z0) {
    float sharpness = hbao.blurSharpness;
    if (HBAO_SHARPNESS_PROFILE) {
        float t = clamp((z0 - hbao.profileForegroundDepth) * hbao.profileInvSpan, 0.0, 1.0);
        sharpness = mix(hbao.blurForegroundSharpness, hbao.blurSharpness, t);
    }
    return max(sharpness, 1.17549435e-38);
}

float hbaoTapWeight(float z, float z0, float slope, int r, float sharpness) {
#ifdef HBAO_PROFILE_CHEAP_BLUR_WEIGHT
    return 1.0 / float(r * r + 1) + 1.0e-6 * (z - z0);  // a constant per tap, one fma: no exp2
#endif
    float delta = (z - slope * float(r) - z0) * sharpness;
    return exp2(-float(r * r) * hbao.blurFalloff - delta * delta);
}

// The blurred AO of viewport pixel p, before the power exponent.
float hbaoBlurredAO(ivec2 p) {
    ivec2 size = hbaoFullSize();
    ivec2 axis = HBAO_BLUR_AXIS == 0 ? ivec2(1, 0) : ivec2(0, 1);
    float z0 = texelFetch(viewDepth, ivec3(p, 0), 0).r;
    float result = 1.0;
    if (!hbaoIsSky(z0) && !hbaoBlurSkippable(p, axis)) {
        float sharpness = hbaoSharpnessAt(z0);
        float total = hbaoAOAt(p), weights = 1.0;
        for (int side = -1; side <= 1; side += 2) {
#ifdef HBAO_PROFILE_CONSTANT_BLUR_DEPTH
            float z1 = z0 * (1.0 + 1.0e-4 * float(side));
#else
            float z1 = texelFetch(viewDepth, ivec3(clamp(p + side * axis, ivec2(0), size - 1), 0), 0).r;
#endif
            float slope = hbaoIsSky(z1) ? 0.0 : z1 - z0;
            for (int r = 1; r <= HBAO_BLUR_RADIUS; ++r) {
                ivec2 t = clamp(p + side * r * axis, ivec2(0), size - 1);
#ifdef HBAO_PROFILE_CONSTANT_BLUR_DEPTH
                float z = z0 * (1.0 + 1.0e-4 * float(t.x - t.y - p.x + p.y));
#else
                float z = texelFetch(viewDepth, ivec3(t, 0), 0).r;
#endif
                if (HBAO_TEST_SKY_TAPS && hbaoIsSky(z)) continue;
                float w = hbaoTapWeight(z, z0, slope, r, sharpness);
                total += w * hbaoAOAt(t);
                weights += w;
            }
        }
        result = hbaoWeightedMean(total, weights);
    }
    return result;
}

#ifndef HBAO_FRAGMENT
#ifdef HBAO_PROFILE_FUSED_BLUR
#define HBAO_FUSED_BLUR true
#else
#define HBAO_FUSED_BLUR (HBAO_BLUR_AXIS == 2)
#endif
// Both axes in one pass. A group reads the AO (reinterleaving as it reads) and the view depths of
// its 16x16 pixels and an apron of the largest blur radius into shared memory once, blurs along x
// for its columns over every row of the tile, then along y from that. Texels past the image edge
// hold the edge's values, as the two-pass blur's clamped taps read them.
#define HBAO_FUSED_APRON 4
#define HBAO_FUSED_TILE_X (HBAO_FUSED_GROUP_X + 2 * HBAO_FUSED_APRON)
#define HBAO_FUSED_TILE_Y (HBAO_FUSED_GROUP_Y + 2 * HBAO_FUSED_APRON)
#ifdef HBAO_PROFILE_FUSED_STRIDE
#define HBAO_FUSED_STRIDE HBAO_PROFILE_FUSED_STRIDE
#else
#define HBAO_FUSED_STRIDE HBAO_FUSED_TILE_X
#endif
shared float fusedDepth[HBAO_FUSED_STRIDE * HBAO_FUSED_TILE_Y];
shared float fusedAO[HBAO_FUSED_STRIDE * HBAO_FUSED_TILE_Y];
shared float fusedX[HBAO_FUSED_TILE_Y * HBAO_FUSED_GROUP_X];

// The fused pass's skip, decided once for the whole group: its pixels widened by the blur
// radius on every side reach every AO value its results depend on (the y taps read x-blurred
// values that reach the radius across), and when every tile under that square is unoccluded all
// of them are exactly 1, and so is every result. The square's rows and columns a tile apart, and
// its last, name every tile it touches. A group that is not skipped blurs every pixel: where a
// pixel's own square is unoccluded its taps are all 1 and so is its weighted mean, so no
// per-pixel test is needed.
bool hbaoGroupBlurSkippable(ivec2 first) {
    ivec2 low = first - HBAO_BLUR_RADIUS;
    ivec2 high = first + ivec2(HBAO_FUSED_GROUP_X - 1, HBAO_FUSED_GROUP_Y - 1) + HBAO_BLUR_RADIUS;
    const int across = (HBAO_FUSED_GROUP_X + 2 * HBAO_FUSED_APRON - 2) / HBAO_TILE_SIZE + 2;
    const int down = (HBAO_FUSED_GROUP_Y + 2 * HBAO_FUSED_APRON - 2) / HBAO_TILE_SIZE + 2;
    for (int j = 0; j < down; ++j) {
        for (int i = 0; i < across; ++i) {
            ivec2 p = min(low + HBAO_TILE_SIZE * ivec2(i, j), high);
            if (!hbaoTileUnoccluded(tileRange[hbaoTileIndex(p)])) return false;
        }
    }
    return true;
}

void hbaoFusedWrite(ivec2 p, float result) {
    if (HBAO_WRITE_OUTPUT) {
        hbaoWriteOutput(p, vec3(pow(result, hbao.powerExponent)), false);
    } else {
        imageStore(finalAOOut, p, vec4(result));
    }
}

void hbaoFusedBlur() {
    const int tileX = HBAO_FUSED_TILE_X, tileY = HBAO_FUSED_TILE_Y, stride = HBAO_FUSED_STRIDE;
    const int groupX = HBAO_FUSED_GROUP_X, apron = HBAO_FUSED_APRON;
    const uint threads = uint(HBAO_FUSED_GROUP_X * HBAO_FUSED_GROUP_Y);
    ivec2 size = hbaoFullSize();
    ivec2 first = ivec2(gl_WorkGroupID.xy) * ivec2(HBAO_FUSED_GROUP_X, HBAO_FUSED_GROUP_Y);
    // The cheapest path, for sky and every other unoccluded region: no fetch, no barrier (the
    // test is the same for every invocation of the group), the result written as is.
    if (hbaoGroupBlurSkippable(first)) {
        ivec2 p = ivec2(gl_GlobalInvocationID.xy);
        if (all(lessThan(p, size))) hbaoFusedWrite(p, 1.0);
        return;
    }
    ivec2 origin = first - apron;
    for (uint i = gl_LocalInvocationIndex; i < uint(tileX * tileY); i += threads) {
        ivec2 local = ivec2(int(i) % tileX, int(i) / tileX);
        ivec2 t = clamp(origin + local, ivec2(0), size - 1);
        int at = local.y * stride + local.x;
#ifdef HBAO_PROFILE_CONSTANT_BLUR_DEPTH
        fusedDepth[at] = 4.0 + 1.0e-3 * float(t.x - t.y);
#else
        fusedDepth[at] = texelFetch(viewDepth, ivec3(t, 0), 0).r;
#endif
#ifdef HBAO_PROFILE_CONSTANT_BLUR_AO
        fusedAO[at] = 0.5 + 1.0e-3 * float(t.x - t.y);
#else
        fusedAO[at] = texelFetch(sliceAO, ivec3(t >> 2, (t.x & 3) + 4 * (t.y & 3)), 0).r;
#endif
    }
    barrier();
    for (uint i = gl_LocalInvocationIndex; i < uint(tileY * groupX); i += threads) {
        int row = int(i) / groupX, column = int(i) % groupX + apron;
        int c = row * stride + column;
        float z0 = fusedDepth[c], result = 1.0;
        if (!hbaoIsSky(z0)) {
            float sharpness = hbaoSharpnessAt(z0), total = fusedAO[c], weights = 1.0;
            for (int side = -1; side <= 1; side += 2) {
                float z1 = fusedDepth[c + side];
                float slope = hbaoIsSky(z1) ? 0.0 : z1 - z0;
                for (int r = 1; r <= HBAO_BLUR_RADIUS; ++r) {
                    float z = fusedDepth[c + side * r];
                    float w = hbaoTapWeight(z, z0, slope, r, sharpness);
                    total += w * fusedAO[c + side * r];
                    weights += w;
                }
            }
            result = hbaoWeightedMean(total, weights);
        }
        fusedX[row * groupX + column - apron] = result;
    }
    barrier();
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, size))) return;
    int x = int(gl_LocalInvocationID.x), y = int(gl_LocalInvocationID.y) + apron;
    float z0 = fusedDepth[y * stride + x + apron], result = 1.0;
    if (!hbaoIsSky(z0)) {
        float sharpness = hbaoSharpnessAt(z0), total = fusedX[y * groupX + x], weights = 1.0;
        for (int side = -1; side <= 1; side += 2) {
            float z1 = fusedDepth[(y + side) * stride + x + apron];
            float slope = hbaoIsSky(z1) ? 0.0 : z1 - z0;
            for (int r = 1; r <= HBAO_BLUR_RADIUS; ++r) {
                float z = fusedDepth[(y + side * r) * stride + x + apron];
                float w = hbaoTapWeight(z, z0, slope, r, sharpness);
                total += w * fusedX[(y + side * r) * groupX + x];
                weights += w;
            }
        }
        result = hbaoWeightedMean(total, weights);
    }
    hbaoFusedWrite(p, result);
}
#endif

#ifdef HBAO_FRAGMENT
// BlurX draws into its target; BlurY into the application's framebuffer over the viewport.
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy) - (HBAO_WRITE_OUTPUT ? hbaoViewportOrigin() : ivec2(0));
    float result = hbaoBlurredAO(p);
    hbaoWriteOutput(p, vec3(HBAO_WRITE_OUTPUT ? pow(result, hbao.powerExponent) : result), false);
}
#else
void main() {
    // The fused pass's barriers are reached by every invocation: the switch is the same for all.
    if (HBAO_FUSED_BLUR) {
        hbaoFusedBlur();
        return;
    }
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, hbaoFullSize()))) return;
    float result = hbaoBlurredAO(p);
    if (HBAO_WRITE_OUTPUT) {
        hbaoWriteOutput(p, vec3(pow(result, hbao.powerExponent)), false);
    } else if (HBAO_BLUR_AXIS == 0) {
        imageStore(blurredXOut, p, vec4(result));
    } else {
        imageStore(finalAOOut, p, vec4(result));
    }
}
#endif

// LinearizeDepth: hardware or view depths -> canonical view depths (FP32, the first layer's: the
// normals and the blur read no other) and the 16 quarter-resolution slices (slice i + 4j holds
// pixel (4x + i, 4y + j); the format of that target, R16F or R32F, is the depth storage, with the
// second layer's depth as a second channel). Sky, far-plane, NaN and infinite depths become
// +infinity. It runs over the slices' extent; threads past the image edge only fill the slice
// texels there, with the nearest image pixel, so clamp-to-edge samples read the edge depth.
#version 450
#extension GL_GOOGLE_include_directive : require
#ifdef HBAO_PROFILE_COVERAGE_DONT_FLATTEN
#extension GL_EXT_control_flow_attributes : require
#endif
#ifdef HBAO_PROFILE_COVERAGE_SUBGROUP
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#endif
#include "HBAOCommon.glsl"
#include "HBAOInputs.glsl"

layout(HBAO_SAMPLED(INPUT_DEPTH)) uniform HBAO_INPUT_SAMPLER inputDepth;
layout(HBAO_SAMPLED(INPUT_SECOND_DEPTH)) uniform HBAO_INPUT_SAMPLER inputSecondDepth;
#ifndef HBAO_FRAGMENT
layout(local_size_x = HBAO_LINEARIZE_GROUP_X, local_size_y = HBAO_LINEARIZE_GROUP_Y) in;
layout(HBAO_STORAGE(VIEW_DEPTH_OUT)) uniform writeonly image2DArray viewDepth;
layout(HBAO_STORAGE(SLICE_DEPTH_OUT)) uniform writeonly image2DArray sliceDepth;
// Tile depth ranges: nearest keys in [0, tiles), farthest in [tiles, 2 tiles); reset before.
layout(std430, HBAO_TILE_BUFFER) buffer TileRanges { uint tileRange[]; };

shared uint groupNearest, groupFarthest;
// The group's counted covered pixels (low 16 bits) and those out of reach (high 16 bits).
shared uint groupCoverage;
// Profiling variants (Tests/Benchmarks/PassProfile) for the count's cost. Candidates: the counted
// row's pixels added a subgroup first (one shared atomic a subgroup, not one a pixel); each
// counted pixel's count stored in a word of its own that one invocation sums; the branch marked
// not to be flattened. Ablations: the out-of-reach test left out (covered pixels only); the
// group's counts kept from the tile buffer (no global atomics).
#ifdef HBAO_PROFILE_COVERAGE_WORDS
shared uint groupCoverageWords[HBAO_LINEARIZE_GROUP_X];
#endif
#ifdef HBAO_PROFILE_LINEARIZE_SLICE_NORMALS
// Profiling trial (Tests/Benchmarks/PassProfile): the group's view depths and a one-pixel apron
// in shared memory, linearized once each, from which every pixel's normal is rebuilt as CoarseAO
// rebuilds it and stored, packed, in slice order: what writing the normal here would cost.
const int HBAO_APRON_X = HBAO_LINEARIZE_GROUP_X + 2, HBAO_APRON_Y = HBAO_LINEARIZE_GROUP_Y + 2;
shared float groupTile[HBAO_APRON_X * HBAO_APRON_Y];
ivec2 hbaoGroupOrigin() {
    return ivec2(gl_WorkGroupID.xy) * ivec2(HBAO_LINEARIZE_GROUP_X, HBAO_LINEARIZE_GROUP_Y) - 1;
}
#define HBAO_NORMAL_SOURCE_TYPE float
#define HBAO_NORMAL_DEPTH(unused, p) \
    groupTile[((p).y - hbaoGroupOrigin().y) * HBAO_APRON_X + ((p).x - hbaoGroupOrigin().x)]
#include "HBAONormals.glsl"
#endif
#ifdef HBAO_PROFILE_TRANSPOSED_SLICES
// Profiling candidate (Tests/Benchmarks/PassProfile): the group's depths go through shared memory
// so that each warp stores texels of two slices rather than one texel of eight.
shared float groupDepth[HBAO_LINEARIZE_GROUP_X * HBAO_LINEARIZE_GROUP_Y];
shared float groupSecond[HBAO_LINEARIZE_GROUP_X * HBAO_LINEARIZE_GROUP_Y];
#endif
#endif

float hbaoLinearize(float d) {
    if (HBAO_DEPTH_TYPE == 2) {
        bool behind = !HBAO_ORTHOGRAPHIC && !(d > 0.0);
        return (!(abs(d) < HBAO_SKY) || behind || !(d < hbao.farViewDepth)) ? HBAO_SKY : d;
    }
    if (!(abs(d) < HBAO_SKY)) return HBAO_SKY;  // NaN or infinite
    // Sky is decided on the stored depth, so a cleared buffer is sky exactly.
    float normalized = (d - hbao.depthRangeMin) * hbao.invDepthRangeSpan;
    if (hbao.skySign * normalized >= hbao.skyThreshold) return HBAO_SKY;
    // Expanded around the far end (d' = skyDepth = depthSky.x * depthSky.y) to avoid cancellation.
    float pivot = hbao.skySign * hbao.skyThreshold;
    float linear = hbao.depthScale * (normalized - pivot) + hbao.depthAtSky;
    float z = HBAO_ORTHOGRAPHIC ? linear : (linear > 0.0 ? 1.0 / linear : HBAO_SKY);
    if (!HBAO_ORTHOGRAPHIC && !(z > 0.0)) return HBAO_SKY;
    return hbaoIsSky(z) ? HBAO_SKY : z;
}

// A slice texel: the first layer's stored depth, and with two layers the second's beside it.
vec4 hbaoSliceTexel(float first, float second) {
    if (!HBAO_DUAL_LAYER) return vec4(hbaoSliceDepth(first));
    return vec4(hbaoSliceDepth(first), hbaoSliceDepth(second), 0.0, 0.0);
}

#ifdef HBAO_FRAGMENT
// Two kinds of draw: hbaoFragmentSlice < 0 writes the full-resolution view depths; slice k writes
// slice k of the 16 (both layers' depths, as the compute pass does), a quarter-resolution draw
// whose texel q holds pixel 4q + (k & 3, k >> 2), clamped to the image as the compute pass does.
layout(location = 0) out vec4 hbaoLinearized;
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    int k = hbaoFragmentSlice;
    ivec2 pixel = k < 0 ? p : min(4 * p + ivec2(k & 3, k >> 2), hbaoFullSize() - 1);
    ivec2 source = pixel + hbaoViewportOrigin();
    float z = hbaoLinearize(HBAO_FETCH_INPUT(inputDepth, source).r);
    float second = HBAO_DUAL_LAYER ? hbaoLinearize(HBAO_FETCH_INPUT(inputSecondDepth, source).r)
                                   : 0.0;
    hbaoLinearized = k < 0 ? vec4(z) : hbaoSliceTexel(z, second);
}
#else
void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    bool inside = all(lessThan(p, hbaoFullSize()));
    if (gl_LocalInvocationIndex == 0u) {
        groupNearest = 0xffffffffu;
        groupFarthest = 0u;
        groupCoverage = 0u;
    }
#ifdef HBAO_PROFILE_COVERAGE_WORDS
    if (gl_LocalInvocationIndex < uint(HBAO_LINEARIZE_GROUP_X))
        groupCoverageWords[gl_LocalInvocationIndex] = 0u;
#endif
#ifdef HBAO_PROFILE_LINEARIZE_SLICE_NORMALS
    for (int i = int(gl_LocalInvocationIndex); i < HBAO_APRON_X * HBAO_APRON_Y;
         i += HBAO_LINEARIZE_GROUP_X * HBAO_LINEARIZE_GROUP_Y) {
        ivec2 t = hbaoGroupOrigin() + ivec2(i % HBAO_APRON_X, i / HBAO_APRON_X);
        // Off the image: never read as a neighbour (hbaoAxisDifference clamps first), but the
        // clamped pixel's depth keeps the slices' clamp-to-edge fill below as it was.
        ivec2 c = clamp(t, ivec2(0), hbaoFullSize() - 1);
        groupTile[i] = hbaoLinearize(HBAO_FETCH_INPUT(inputDepth, c + hbaoViewportOrigin()).r);
    }
#endif
    barrier();
    bool slices = HBAO_RENDER_MASK == 0 && all(lessThan(p, 4 * hbaoQuarterSize()));
    if (inside || slices) {
        ivec2 clamped = min(p, hbaoFullSize() - 1);
        ivec2 source = clamped + hbaoViewportOrigin();
#ifdef HBAO_PROFILE_LINEARIZE_SLICE_NORMALS
        // The tile holds the clamped pixel's depth at p, as the fetch below reads it.
        float z = HBAO_NORMAL_DEPTH(0.0, p);
#else
        float z = hbaoLinearize(HBAO_FETCH_INPUT(inputDepth, source).r);
#endif
        float second = HBAO_DUAL_LAYER ? hbaoLinearize(HBAO_FETCH_INPUT(inputSecondDepth, source).r)
                                       : 0.0;
        if (inside) {
            imageStore(viewDepth, ivec3(p, 0), vec4(z));
#ifdef HBAO_PROFILE_LINEARIZE_SLICE_NORMALS
            {
                int slice = (p.x & 3) + 4 * (p.y & 3);
                float stored = hbaoSliceDepth(z);
                sliceNormalWords[hbaoSliceTexelIndex(p >> 2, slice)] =
                    hbaoIsSky(stored) ? 0u : hbaoPackNormal(hbaoReconstructNormal(0.0, p, z));
            }
#endif
            if (HBAO_RENDER_MASK == 0 && !hbaoIsSky(z)) {
                atomicMin(groupNearest, hbaoDepthKey(z));
                atomicMax(groupFarthest, hbaoDepthKey(z));
            }
            // Coverage is judged on the depth CoarseAO reads: the slice's, which FP16 storage
            // rounds (and turns into sky past 65504).
#ifndef HBAO_PROFILE_NO_COVERAGE
            // Coverage is counted on every 16th row (hbaoCountsCoverage), which is plenty for a
            // share: on lavapipe counting every pixel made this pass 28 % slower at 640x360.
            float stored = hbaoSliceDepth(z);
#if defined(HBAO_PROFILE_COVERAGE_SUBGROUP)
            if (HBAO_RENDER_MASK == 0 && hbaoCountsCoverage(p)) {
                uint counted = hbaoIsSky(stored) ? 0u
                               : hbaoOutOfReach(p, stored) ? 0x10001u : 1u;
                uint sum = subgroupAdd(counted);
                if (subgroupElect() && sum != 0u) atomicAdd(groupCoverage, sum);
            }
#elif defined(HBAO_PROFILE_COVERAGE_WORDS)
            // One counted row a group (its rows are 8 of a multiple of 16): a word a pixel.
            if (HBAO_RENDER_MASK == 0 && hbaoCountsCoverage(p) && !hbaoIsSky(stored))
                groupCoverageWords[p.x % HBAO_LINEARIZE_GROUP_X] =
                    hbaoOutOfReach(p, stored) ? 0x10001u : 1u;
#elif defined(HBAO_PROFILE_COVERAGE_DONT_FLATTEN)
            [[dont_flatten]] if (HBAO_RENDER_MASK == 0 && hbaoCountsCoverage(p) &&
                                 !hbaoIsSky(stored))
                atomicAdd(groupCoverage, hbaoOutOfReach(p, stored) ? 0x10001u : 1u);
#elif defined(HBAO_PROFILE_COVERAGE_NO_REACH)
            if (HBAO_RENDER_MASK == 0 && hbaoCountsCoverage(p) && !hbaoIsSky(stored))
                atomicAdd(groupCoverage, 1u);
#else
            if (HBAO_RENDER_MASK == 0 && hbaoCountsCoverage(p) && !hbaoIsSky(stored))
                atomicAdd(groupCoverage, hbaoOutOfReach(p, stored) ? 0x10001u : 1u);
#endif
#endif
        }
#ifdef HBAO_PROFILE_TRANSPOSED_SLICES
        groupDepth[gl_LocalInvocationIndex] = z;
        groupSecond[gl_LocalInvocationIndex] = second;
#else
        if (slices) {
            int slice = (p.x & 3) + 4 * (p.y & 3);
            imageStore(sliceDepth, ivec3(p >> 2, slice), hbaoSliceTexel(z, second));
        }
#endif
    }
    barrier();
#ifdef HBAO_PROFILE_TRANSPOSED_SLICES
    {
        // Thread t stores texel t % n of slice t / n of the group's n slice texels of each slice.
        const int texelsAcross = HBAO_LINEARIZE_GROUP_X / 4;
        const int texels = texelsAcross * (HBAO_LINEARIZE_GROUP_Y / 4);
        int t = int(gl_LocalInvocationIndex);
        int slice = t / texels, texel = t % texels;
        ivec2 local = 4 * ivec2(texel % texelsAcross, texel / texelsAcross) +
                      ivec2(slice & 3, slice >> 2);
        ivec2 pixel = ivec2(gl_WorkGroupID.xy) *
                          ivec2(HBAO_LINEARIZE_GROUP_X, HBAO_LINEARIZE_GROUP_Y) + local;
        if (HBAO_RENDER_MASK == 0 && all(lessThan(pixel, 4 * hbaoQuarterSize()))) {
            int i = local.y * HBAO_LINEARIZE_GROUP_X + local.x;
            ivec2 q = pixel >> 2;
            imageStore(sliceDepth, ivec3(q, slice), hbaoSliceTexel(groupDepth[i], groupSecond[i]));
        }
    }
#endif
#ifdef HBAO_PROFILE_COVERAGE_WORDS
    if (gl_LocalInvocationIndex == 0u) {
        uint sum = 0u;
        for (int i = 0; i < HBAO_LINEARIZE_GROUP_X; ++i) sum += groupCoverageWords[i];
        groupCoverage = sum;
    }
#endif
    // A group lies inside one tile (Source/Core/PassPlan.cpp asserts it): one global atomic per
    // group.
    if (HBAO_RENDER_MASK == 0 && gl_LocalInvocationIndex == 0u && groupNearest != 0xffffffffu) {
        uint tile = hbaoTileIndex(p);
        atomicMin(tileRange[tile], groupNearest);
        atomicMax(tileRange[hbao.tileCount + tile], groupFarthest);
    }
#ifdef HBAO_PROFILE_COVERAGE_NO_GLOBAL
    // Profiling ablation: the group's counts never reach the tile buffer.
    if (groupCoverage == 0x7fffffffu)
#endif
    if (HBAO_RENDER_MASK == 0 && gl_LocalInvocationIndex == 0u && groupCoverage != 0u) {
        uint bank = hbaoTileIndex(p) % uint(HBAO_COVERAGE_BANKS);
        uint counters = 2u * hbao.tileCount + 2u * bank;
        atomicAdd(tileRange[counters + HBAO_COVERAGE_COVERED], groupCoverage & 0xffffu);
        atomicAdd(tileRange[counters + HBAO_COVERAGE_OUT_OF_REACH], groupCoverage >> 16u);
    }
}
#endif

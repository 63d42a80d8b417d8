// CoarseAO: the horizon-based estimator on one quarter-resolution slice per z, with that slice's
// jitter: 8 directions x StepCount steps, offsets rounded to whole slice texels.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "HBAOCommon.glsl"
#ifdef HBAO_PROFILE_HALF_PAIRED_TERMS
#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require
#endif
#if defined(HBAO_PROFILE_HALF_PAIRED_TERMS) || defined(HBAO_PROFILE_ROLLED_DIRECTIONS) || \
    defined(HBAO_PROFILE_ROLLED_STEPS)
#extension GL_EXT_control_flow_attributes : require
#endif
#include "HBAOInputs.glsl"
#ifndef HBAO_FRAGMENT
#include "HBAOOutput.glsl"  // where nothing reads the slices, the pass writes the output itself
#endif

// Profiling variants, compiled only by Tests/Benchmarks/PassProfile (the library never defines
// them): HBAO_PROFILE_CONSTANT_SAMPLES makes each sample's depth from its offset instead of
// fetching it, HBAO_PROFILE_CONSTANT_NORMAL faces every normal to the camera (no neighbour
// fetches), HBAO_PROFILE_CHEAP_SAMPLE takes a sample's depth as its term (no position, no
// cosine), HBAO_PROFILE_BUFFER_SAMPLES reads the samples from a buffer (below), and
// HBAO_PROFILE_SHARED_DEPTH runs groups of 4x4 texels of all 16 slices, a 16x16
// block of pixels whose view depths (with a one-pixel apron) it reads once into shared memory
// for the normals. HBAO_PROFILE_WRITE_SLICE_NORMALS writes each texel's rebuilt normal, packed
// octahedrally into two 16-bit snorms, to a buffer in slice order and nothing else; with
// HBAO_PROFILE_SLICE_NORMALS the pass reads its normal from there (one coherent load, not five
// scattered full-resolution depths): what a normal written once by an earlier pass would cost.
// HBAO_PROFILE_ROLLED_DIRECTIONS keeps the direction loop rolled, HBAO_PROFILE_ROLLED_STEPS the
// step loop.
#if defined(HBAO_PROFILE_SHARED_DEPTH) && !defined(HBAO_FRAGMENT)
#define HBAO_GROUP_PIXELS 16
#define HBAO_GROUP_APRON (HBAO_GROUP_PIXELS + 2)
shared float groupDepth[HBAO_GROUP_APRON * HBAO_GROUP_APRON];
#define HBAO_NORMAL_DEPTH(viewDepth, p) hbaoGroupDepth(p)
float hbaoGroupDepth(ivec2 p) {
    ivec2 l = p - (HBAO_GROUP_PIXELS * ivec2(gl_WorkGroupID.xy) - 1);
    return groupDepth[l.y * HBAO_GROUP_APRON + l.x];
}
#endif
#include "HBAONormals.glsl"

layout(HBAO_SAMPLED(INPUT_NORMALS)) uniform HBAO_INPUT_SAMPLER inputNormals;
layout(HBAO_SAMPLED(SLICE_DEPTH)) uniform sampler2DArray sliceDepth;
#ifdef HBAO_PROFILE_BUFFER_SAMPLES
// The slice depths as a buffer of halves, slice-major then row-major, read through the load path
// rather than the texture units (the profile fills it with a copy of the slice target).
layout(std430, set = 0, binding = HBAO_SLOT_COUNT) readonly buffer SliceHalves { uint sliceWords[]; };
float hbaoSliceDepthAt(vec3 uvw) {
    uvec2 size = uvec2(hbao.quarterSize);
    uvec2 q = uvec2(clamp(ivec2(uvw.xy * hbao.quarterSize), ivec2(0), ivec2(size) - 1));
    uint i = (uint(uvw.z) * size.y + q.y) * size.x + q.x;
    return unpackHalf2x16(sliceWords[i >> 1u] >> ((i & 1u) * 16u)).x;
}
#else
float hbaoSliceDepthAt(vec3 uvw) { return textureLod(sliceDepth, uvw, 0.0).r; }
#endif
#ifdef HBAO_PROFILE_DOUBLE_FETCH
// Profiling ablations: each sample fetched twice (the second a quarter texel over, the same texel
// under nearest filtering, so the value is the same), and its twin with the second fetch's
// arithmetic but no fetch: what the texture path's throughput costs the pass.
float hbaoDoubledSliceDepthAt(vec3 uvw) {
    float a = hbaoSliceDepthAt(uvw);
    vec3 other = uvw + vec3(0.25 * hbao.invQuarterSize.x, 0.0, 0.0);
#ifdef HBAO_PROFILE_DOUBLE_FETCH_TWIN
    float b = min(a, other.x + 1.0e30);
#else
    float b = hbaoSliceDepthAt(other);
#endif
    return 0.5 * (a + b);
}
#define HBAO_SAMPLE_DEPTH_AT hbaoDoubledSliceDepthAt
#else
#define HBAO_SAMPLE_DEPTH_AT hbaoSliceDepthAt
#endif
layout(HBAO_SAMPLED(VIEW_DEPTH)) uniform sampler2DArray viewDepth;  // full-resolution FP32
#if defined(HBAO_PROFILE_SHARED_DEPTH) && !defined(HBAO_FRAGMENT)
layout(local_size_x = 4, local_size_y = 4, local_size_z = HBAO_SLICE_COUNT) in;
#elif defined(HBAO_PROFILE_GROUP_X) && !defined(HBAO_FRAGMENT)
// Profiling candidate: groups of HBAO_PROFILE_GROUP_X x HBAO_PROFILE_GROUP_Y texels (wider
// warps: a warp reads fewer rows of a slice); a group then spans several tiles across.
layout(local_size_x = HBAO_PROFILE_GROUP_X, local_size_y = HBAO_PROFILE_GROUP_Y,
       local_size_z = HBAO_COARSE_GROUP_SLICES) in;
#elif !defined(HBAO_FRAGMENT)
layout(local_size_x = 8, local_size_y = 8, local_size_z = HBAO_COARSE_GROUP_SLICES) in;
#endif
#ifndef HBAO_FRAGMENT
layout(HBAO_STORAGE(SLICE_AO_OUT)) uniform writeonly image2DArray sliceAO;
layout(std430, HBAO_TILE_BUFFER) readonly buffer TileRanges { uint tileRange[]; };
#endif

// A sample's slice texel: its centre texel plus the offset, rounded to the nearest whole texel
// with ties to even, as the reference rounds. The centre comes shifted by 1.5 * 2^23, where a
// float keeps no fraction bits, so the one addition rounds (exactly: the centre is a whole number
// under 2^12 and the radius bound, HBAO_MAX_RADIUS_PIXELS, keeps the offset under 2^20 + 1) and a
// subtraction takes the shift away: two full-rate operations an axis, where rounding, converting
// to int and back took conversions that run at a fraction of the rate of arithmetic on GPUs.
// GLSL before 4.00 has neither `precise` (without which a compiler may fold the shift away) nor
// fma: there roundEven does the same. So does the D3D build (HBAO_EXPLICIT_ROUNDING): spirv-cross
// drops `precise` from the fma, and vkd3d's translation of the DXBC to SPIR-V marks nothing
// exact, so lavapipe folded the shift away and the samples went unrounded (the D3D12 scene
// test's odd-size frame read 23/255 from the reference).
const float HBAO_ROUNDING_SHIFT = 12582912.0;
#if __VERSION__ >= 400 && !defined(HBAO_EXPLICIT_ROUNDING)
vec2 hbaoSampleTexel(float ray, vec2 direction, vec2 shiftedCentre) {
    precise vec2 shifted = fma(vec2(ray), direction, shiftedCentre);
    precise vec2 whole = shifted - HBAO_ROUNDING_SHIFT;
    return whole;
}
#else
vec2 hbaoSampleTexel(float ray, vec2 direction, vec2 shiftedCentre) {
    return roundEven((shiftedCentre - HBAO_ROUNDING_SHIFT) + ray * direction);
}
#endif

// The reference returns 0 where the sample's distance is 0. Here the squared distance is kept
// from under the smallest normal float instead, which gives 0 there too (the dot product is then
// 0 as well, and the bias is not negative) and changes no other term: a sample is a whole slice
// texel from its centre, on another view ray, so its squared distance is 0 or far above that
// bound. Without the early return the driver's CoarseAO needs 48 registers rather than 64 (an
// NVIDIA H200, Tests/Benchmarks/Results/pass_profile.md).
float hbaoSampleTerm(vec3 centre, vec3 normal, vec3 samplePosition, float invRadius2) {
    vec3 v = samplePosition - centre;
    float length2 = dot(v, v);
    float cosine = dot(normal, v) * inversesqrt(max(length2, 1.17549435e-38));
    return clamp(cosine - hbao.bias, 0.0, 1.0) * clamp(1.0 - length2 * invRadius2, 0.0, 1.0);
}

// The view position of a sample at depth z whose (uv * uvToViewScale + uvToViewOffset) is viewXY.
vec3 hbaoSamplePosition(vec2 viewXY, float z) {
    return vec3(HBAO_ORTHOGRAPHIC ? viewXY : viewXY * z, z);
}

// The term of a sample at slice depth z, which may be sky (+infinity): 0 there, as the reference
// gives it. The compute passes hold a sky depth at 1e30 instead of testing for it, one operation
// a sample where the test and its select were two (on an NVIDIA H200 CoarseAO took 2.6 % less at
// 4K, Tests/Benchmarks/Results/pass_profile.md, tenth round). At 1e30 the squared distance
// overflows to +infinity, so the falloff is 0 (invRadius2 is held at or above the smallest normal
// float for that, or infinity x 0 would be NaN), and the cosine factor is finite (a finite dot
// product times the reciprocal square root of infinity, 0): the term is exactly 0. A real slice
// depth is under 1e30 (hbaoIsSky), so min() leaves it as it is. The fragment path, for GL 3.x
// drivers that need not keep infinities, tests the depth.
float hbaoSkySampleTerm(vec3 centre, vec3 normal, vec2 viewXY, float z, float invRadius2) {
#ifdef HBAO_FRAGMENT
    if (hbaoIsSky(z)) return 0.0;
    return hbaoSampleTerm(centre, normal, hbaoSamplePosition(viewXY, z), invRadius2);
#else
    return hbaoSampleTerm(centre, normal, hbaoSamplePosition(viewXY, min(z, 1.0e30)), invRadius2);
#endif
}

float hbaoCoarseAO(ivec2 q, int slice) {
    ivec2 ij = ivec2(slice & 3, slice >> 2);
    ivec2 full = 4 * q + ij;
    float z = texelFetch(sliceDepth, ivec3(q, slice), 0).r;
    if (hbaoIsSky(z)) return 1.0;

    vec3 centre = hbaoViewPosition(full, z);
    // Rebuilt here from the full-resolution depths rather than read from a normal target: two
    // gathers instead of a full-resolution pass writing and reading 8 bytes a pixel. Five
    // fetches before GLSL 4.00 and in the D3D build: there the second gather's neighbour above
    // came back wrong in the orthographic view-depth variant (the D3D12 conformance case
    // OrthographicViewDepths read CoarseAO 11.5/255 from the reference, through vkd3d-compiler
    // 2.1's DXBC run by vkd3d on lavapipe; the same gathers pass every Vulkan and GL case, and
    // the fetches every D3D one).
    vec3 normal;
    if (HBAO_INPUT_NORMALS) {
        normal = hbaoDecodeNormal(HBAO_FETCH_INPUT(inputNormals, full + hbaoViewportOrigin()).rgb);
    } else {
#if __VERSION__ >= 400 && !defined(HBAO_PROFILE_SHARED_DEPTH) && !defined(HBAO_D3D)
        normal = hbaoReconstructNormalGathered(viewDepth, full);
#else
        normal = hbaoReconstructNormal(viewDepth, full, HBAO_NORMAL_DEPTH(viewDepth, full));
#endif
    }
#ifdef HBAO_PROFILE_CONSTANT_NORMAL
    normal = vec3(0.0, 0.0, -1.0);
#endif
#ifdef HBAO_PROFILE_SLICE_NORMALS
    normal = hbaoUnpackNormal(sliceNormalWords[hbaoSliceTexelIndex(q, slice)]);
#endif
    float radiusPixels = hbao.radiusToScreen / (HBAO_ORTHOGRAPHIC ? 1.0 : z);
    float invRadius2 = hbao.invRadiusSquared;
    if (HBAO_BACKGROUND_AO) {
        float s = max(1.0, hbao.backgroundRadiusPixels / radiusPixels);
        radiusPixels *= s;
        invRadius2 /= s * s;
    }
    if (HBAO_FOREGROUND_AO) {
        float s = min(1.0, hbao.foregroundRadiusPixels / radiusPixels);
        radiusPixels *= s;
        invRadius2 /= s * s;
    }
    if (radiusPixels < 1.0) return 1.0;  // nothing resolvable: no samples
    // A radius beyond about 1e19 (or one widened that far) has an inverse square that flushes to 0,
    // where every finite falloff is 1 all the same. Held at the smallest normal float instead, so
    // that a sky sample's infinite squared distance gives a falloff of 0 (hbaoSkySampleTerm) and
    // not infinity x 0, NaN, whose clamp GLSL leaves undefined; a finite one's, under 2e30, still
    // rounds to 1.
    invRadius2 = max(invRadius2, 1.17549435e-38);
    radiusPixels = min(radiusPixels, HBAO_MAX_RADIUS_PIXELS);

    HBAOSliceJitter jitter = hbao.sliceJitter[slice];
    float stepSize = (radiusPixels * 0.25) / float(HBAO_STEP_COUNT + 1);
    ivec2 fullSize = hbaoFullSize();
    float smallScale = 0.0, largeScale = 0.0;
    // A sample's view position from its slice texel: one multiply-add per axis (and the depth's
    // multiply), the slice's sub-pixel offset folded into the constant term.
    vec2 texelToView = 4.0 * hbao.invFullSize * hbao.uvToViewScale;
    vec2 sliceToView = (vec2(ij) + 0.5) * hbao.invFullSize * hbao.uvToViewScale + hbao.uvToViewOffset;
    // Slice texels stay floats: the sampler's clamp to edge does what clamping the texel did
    // (nearest filtering at the texel's centre reads exactly that texel).
    vec2 shiftedCentre = vec2(q) + HBAO_ROUNDING_SHIFT;
    vec2 texelToUV = hbao.invQuarterSize, uvAtTexel0 = 0.5 * hbao.invQuarterSize;
    float layer = float(slice);
#ifdef HBAO_PROFILE_HALF_PAIRED_TERMS
    // Profiling trial: both directions of a pair at once, their sample terms in f16vec2 (two
    // samples an instruction where the GPU packs half2), the positions and fetches as shipped;
    // the default frame's features only (one layer, clamp to edge). Not held to the shipped
    // output: the terms round to FP16.
    f16vec3 halfNormal = f16vec3(normal);
    float16_t halfBias = float16_t(hbao.bias), halfInvRadius2 = float16_t(invRadius2);
    // Unrolled, as the driver unrolls the shipped loop (without the attribute it kept this one).
    [[unroll]] for (int d = 0; d < HBAO_DIRECTION_COUNT; d += 2) {
        vec4 pair = jitter.directionPairs[d >> 1];
        float ray = 1.0 + jitter.startOffset * stepSize;
        [[unroll]] for (int step = 0; step < HBAO_STEP_COUNT; ++step, ray += stepSize) {
            vec2 sqA = hbaoSampleTexel(ray, pair.xy, shiftedCentre);
            vec2 sqB = hbaoSampleTexel(ray, pair.zw, shiftedCentre);
            float szA = hbaoSliceDepthAt(vec3(sqA * texelToUV + uvAtTexel0, layer));
            float szB = hbaoSliceDepthAt(vec3(sqB * texelToUV + uvAtTexel0, layer));
            vec3 vA = hbaoSamplePosition(sqA * texelToView + sliceToView, szA) - centre;
            vec3 vB = hbaoSamplePosition(sqB * texelToView + sliceToView, szB) - centre;
            // Beyond the radius the falloff is 0 anyway; clamping keeps the squares finite.
            vA = clamp(vA, -128.0, 128.0);
            vB = clamp(vB, -128.0, 128.0);
            f16vec2 vx = f16vec2(vA.x, vB.x), vy = f16vec2(vA.y, vB.y), vz = f16vec2(vA.z, vB.z);
            f16vec2 length2 = vx * vx + vy * vy + vz * vz;
            f16vec2 cosine = (halfNormal.x * vx + halfNormal.y * vy + halfNormal.z * vz) *
                             inversesqrt(max(length2, float16_t(1.0e-4)));
            f16vec2 term = clamp(cosine - halfBias, float16_t(0.0), float16_t(1.0)) *
                           clamp(float16_t(1.0) - length2 * halfInvRadius2, float16_t(0.0),
                                 float16_t(1.0));
            vec2 terms = vec2(hbaoIsSky(szA) ? 0.0 : float(term.x), hbaoIsSky(szB) ? 0.0 : float(term.y));
            if (step == 0) {
                smallScale += terms.x + terms.y;
            } else {
                largeScale += terms.x + terms.y;
            }
        }
    }
#else
    // Profiling candidates (Tests/Benchmarks/PassProfile): the direction loop, or both loops, kept
    // rolled, for fewer registers (more resident warps) at the cost of the loops' own instructions.
#ifdef HBAO_PROFILE_ROLLED_DIRECTIONS
    [[dont_unroll]]
#endif
    for (int d = 0; d < HBAO_DIRECTION_COUNT; ++d) {
        vec4 pair = jitter.directionPairs[d >> 1];
        vec2 direction = (d & 1) == 0 ? pair.xy : pair.zw;
        float ray = 1.0 + jitter.startOffset * stepSize;
#ifdef HBAO_PROFILE_ROLLED_STEPS
        [[dont_unroll]]
#endif
        for (int step = 0; step < HBAO_STEP_COUNT; ++step, ray += stepSize) {
            vec2 sq = hbaoSampleTexel(ray, direction, shiftedCentre);
            float term = 0.0;
            bool offImage = false;
            if (HBAO_CLAMP_TO_BORDER) {
                vec2 sp = 4.0 * sq + vec2(ij);
                offImage = any(lessThan(sp, vec2(0.0))) || any(greaterThanEqual(sp, vec2(fullSize)));
            }
            if (!offImage) {
                vec3 uvw = vec3(sq * texelToUV + uvAtTexel0, layer);
                vec2 viewXY = sq * texelToView + sliceToView;
                // With two layers one fetch gives both depths (the second in the second channel).
                float sz, sz2 = 0.0;
                if (HBAO_DUAL_LAYER) {
                    vec2 both = textureLod(sliceDepth, uvw, 0.0).rg;
                    sz = both.x;
                    sz2 = both.y;
                } else {
#ifdef HBAO_PROFILE_CONSTANT_SAMPLES
                    sz = z + 1.0e-3 * (uvw.x - uvw.y);
#else
                    sz = HBAO_SAMPLE_DEPTH_AT(uvw);
#endif
                }
#ifdef HBAO_PROFILE_CHEAP_SAMPLE
                term = hbaoIsSky(sz) ? 0.0 : sz * 1.0e-6;
#else
                term = hbaoSkySampleTerm(centre, normal, viewXY, sz, invRadius2);
#endif
                if (HBAO_DUAL_LAYER)
                    term = max(term, hbaoSkySampleTerm(centre, normal, viewXY, sz2, invRadius2));
            }
            if (step == 0) {
                smallScale += term;
            } else {
                largeScale += term;
            }
        }
    }
#endif
    float ao = (smallScale * hbao.smallScaleWeight + largeScale * hbao.largeScaleWeight) * hbao.sampleWeight;
    if (HBAO_DEPTH_THRESHOLD) ao *= clamp((1.0 - z / hbao.thresholdMaxViewDepth) * hbao.thresholdSharpness, 0.0, 1.0);
    return clamp(1.0 - 2.0 * ao, 0.0, 1.0);
}

#ifdef HBAO_FRAGMENT
// One draw per slice (hbaoFragmentSlice) into that layer of the slice AO; no tile skipping.
layout(location = 0) out vec4 hbaoSliceAO;
void main() {
    ivec2 q = ivec2(gl_FragCoord.xy);
    int slice = hbaoFragmentSlice;
    ivec2 full = 4 * q + ivec2(slice & 3, slice >> 2);
    hbaoSliceAO = vec4(any(greaterThanEqual(full, hbaoFullSize())) ? 1.0 : hbaoCoarseAO(q, slice));
}
#elif defined(HBAO_PROFILE_WRITE_SLICE_NORMALS)
void main() {
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(id.xy, hbaoQuarterSize()))) return;
    ivec2 full = 4 * id.xy + ivec2(id.z & 3, id.z >> 2);
    if (any(greaterThanEqual(full, hbaoFullSize()))) return;
    float z = texelFetch(sliceDepth, id, 0).r;
    vec3 n = hbaoReconstructNormal(viewDepth, full, HBAO_NORMAL_DEPTH(viewDepth, full));
    sliceNormalWords[hbaoSliceTexelIndex(id.xy, id.z)] = hbaoIsSky(z) ? 0u : hbaoPackNormal(n);
}
#elif defined(HBAO_PROFILE_SHARED_DEPTH)
void main() {
    ivec2 origin = HBAO_GROUP_PIXELS * ivec2(gl_WorkGroupID.xy) - 1;
    for (uint i = gl_LocalInvocationIndex; i < uint(HBAO_GROUP_APRON * HBAO_GROUP_APRON);
         i += gl_WorkGroupSize.x * gl_WorkGroupSize.y * gl_WorkGroupSize.z) {
        ivec2 p = origin + ivec2(i % uint(HBAO_GROUP_APRON), i / uint(HBAO_GROUP_APRON));
        bool inside = all(greaterThanEqual(p, ivec2(0))) && all(lessThan(p, hbaoFullSize()));
        groupDepth[i] = inside ? texelFetch(viewDepth, ivec3(p, 0), 0).r : HBAO_SKY;
    }
    barrier();
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(id.xy, hbaoQuarterSize()))) return;
    ivec2 full = 4 * id.xy + ivec2(id.z & 3, id.z >> 2);
    uvec2 tile = gl_WorkGroupID.xy / uvec2(HBAO_TILE_SIZE / HBAO_GROUP_PIXELS);
    bool skip = hbaoTileUnoccluded(tileRange[tile.y * hbao.tileGrid.x + tile.x]);
    float ao = skip || any(greaterThanEqual(full, hbaoFullSize())) ? 1.0
                                                                  : hbaoCoarseAO(id.xy, id.z);
    imageStore(sliceAO, id, vec4(ao));
}
#else
void main() {
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(id.xy, hbaoQuarterSize()))) return;
    ivec2 full = 4 * id.xy + ivec2(id.z & 3, id.z >> 2);
    // A group covers exactly one tile of each of its slices; an unoccluded tile takes no samples.
    // Slice texels past the image edge are never reinterleaved.
#ifdef HBAO_PROFILE_GROUP_X
    uint tileX = gl_WorkGroupID.x * HBAO_PROFILE_GROUP_X * 4 / HBAO_TILE_SIZE;
    uint tileY = gl_WorkGroupID.y * HBAO_PROFILE_GROUP_Y * 4 / HBAO_TILE_SIZE;
    bool skip = true;
    for (uint t = 0u; t < uint(HBAO_PROFILE_GROUP_X * 4 / HBAO_TILE_SIZE); ++t)
        skip = skip && (tileX + t >= hbao.tileGrid.x ||
                        hbaoTileUnoccluded(tileRange[tileY * hbao.tileGrid.x + tileX + t]));
#else
    bool skip = hbaoTileUnoccluded(tileRange[gl_WorkGroupID.y * hbao.tileGrid.x + gl_WorkGroupID.x]);
#endif
    bool inside = all(lessThan(full, hbaoFullSize()));
    float ao = skip || !inside ? 1.0 : hbaoCoarseAO(id.xy, id.z);
    if (HBAO_WRITE_OUTPUT) {
        // Nothing blurs and no composite follows: each texel's AO goes straight to its pixel, with
        // the power exponent and the blend mode, as ReinterleaveAO would write it (without its
        // rounding to the R16F slices). Texels past the image edge have no pixel.
        if (inside) hbaoWriteOutput(full, vec3(pow(ao, hbao.powerExponent)), false);
    } else {
        imageStore(sliceAO, id, vec4(ao));
    }
}
#endif

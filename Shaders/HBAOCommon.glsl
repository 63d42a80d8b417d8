// Shared by every HBAO+ compute shader: the constant block, the specialisation constants and the
// helpers every pass uses. Functions take their resources as arguments; the only global is the
// constant block.
#ifndef HBAO_COMMON_GLSL
#define HBAO_COMMON_GLSL

#include "HBAOBindings.h"
#include "HBAOShared.h"
#include "HBAOSwitches.h"

// One source for both APIs; resources are declared by their slot's name (HBAOBindings.h).
// Vulkan: one descriptor set, binding = slot, switches are specialisation constants. GL (HBAO_GL,
// defined by Source/RHI/GL): sampled slots are texture units of the same number, storage images
// take their image unit, the constant block and the tile buffer binding 0 of their kinds;
// switches are constants whose values the GL backend defines before this file
// (HBAO_DUAL_LAYER_VALUE and so on). D3D (HBAO_D3D, defined by Shaders/D3D for the SPIR-V that
// spirv-cross turns into HLSL, which names each register by its binding): storage images take
// their image unit and the tile buffer HBAO_D3D_TILES_UAV, so that their registers are u0-u7.
#ifdef HBAO_GL
#define HBAO_SAMPLED(slot) binding = HBAO_SLOT_##slot
#define HBAO_STORAGE(slot) binding = HBAO_IMAGE_UNIT_##slot
#define HBAO_TILE_BUFFER binding = 0
#define HBAO_CONSTANT_BUFFER binding = 0
#define HBAO_SWITCH(id, type, name, value) const type name = name##_VALUE;
#elif defined(HBAO_D3D)
#define HBAO_SAMPLED(slot) set = 0, binding = HBAO_SLOT_##slot
#define HBAO_STORAGE(slot) set = 0, binding = HBAO_IMAGE_UNIT_##slot
#define HBAO_TILE_BUFFER set = 0, binding = HBAO_D3D_TILES_UAV
#define HBAO_CONSTANT_BUFFER set = 0, binding = HBAO_SLOT_CONSTANTS
#define HBAO_SWITCH(id, type, name, value) layout(constant_id = id) const type name = value;
#else
#define HBAO_SAMPLED(slot) set = 0, binding = HBAO_SLOT_##slot
#define HBAO_STORAGE(slot) set = 0, binding = HBAO_SLOT_##slot
#define HBAO_TILE_BUFFER set = 0, binding = HBAO_SLOT_TILES
#define HBAO_CONSTANT_BUFFER set = 0, binding = HBAO_SLOT_CONSTANTS
#define HBAO_SWITCH(id, type, name, value) layout(constant_id = id) const type name = value;
#endif

layout(std140, HBAO_CONSTANT_BUFFER) uniform HBAOConstantsBlock { HBAOFrameConstants hbao; };

// The GL fragment path (GL 3.2-4.2, HBAO_FRAGMENT): every pass is a full-screen draw whose
// fragment is the pixel (or slice texel) a compute thread would be; per-slice passes are one
// draw per slice, told which by this uniform. No images, no storage buffers, no atomics: the
// per-tile classification is the compute path's alone.
#ifdef HBAO_FRAGMENT
uniform int hbaoFragmentSlice;
#endif

// The switches (HBAOSwitches.h): one pipeline (Vulkan) or program (GL) per combination that a
// frame uses, each with the logic of the switches that are off compiled out.
HBAO_SPECIALISED_SWITCHES(HBAO_SWITCH)

// Sky and every pixel without geometry is stored as +infinity; the test also catches NaN.
#define HBAO_SKY uintBitsToFloat(0x7f800000u)
bool hbaoIsSky(float z) { return !(z < 1.0e30); }

// A finite z below 65520 rounded to the nearest FP16 value, ties to even, as the reference's
// RoundToHalf: done here because a store to an R16F target rounds as the driver likes (lavapipe
// and llvmpipe truncate toward zero), and a value FP16 holds exactly is stored as it is. Normal
// halves keep 10 of FP32's 23 fraction bits, rounded on the bits (a carry into the exponent is the
// right result); below 2^-14 the halves are subnormal, spaced 2^-24, and scaling by that power of
// two is exact.
float hbaoRoundToHalf(float z) {
    uint bits = floatBitsToUint(z);
    if ((bits & 0x7fffffffu) < 0x38800000u) return roundEven(z * 16777216.0) * (1.0 / 16777216.0);
    return uintBitsToFloat((bits + 0x0fffu + ((bits >> 13u) & 1u)) & ~0x1fffu);
}

// The depth a slice stores. With FP16 storage it is rounded as the reference rounds, and a finite
// depth that FP16 cannot hold (65520 and more round to infinity) is written as +infinity, i.e.
// sky: Vulkan lets a driver clamp an overflowing float-to-half conversion to 65504 instead, which
// would put false geometry at 65504.
float hbaoSliceDepth(float z) {
    if (!HBAO_FP16_DEPTH) return z;
    return !(z < 65520.0) ? HBAO_SKY : hbaoRoundToHalf(z);
}

// The canonical view-space position of a viewport pixel (possibly off-screen) at view depth z.
vec3 hbaoViewPosition(ivec2 pixel, float z) {
    vec2 uv = (vec2(pixel) + 0.5) * hbao.invFullSize;
    float k = HBAO_ORTHOGRAPHIC ? 1.0 : z;
    return vec3((uv * hbao.uvToViewScale + hbao.uvToViewOffset) * k, z);
}

ivec2 hbaoViewportOrigin() { return ivec2(hbao.viewportOrigin); }
ivec2 hbaoFullSize() { return ivec2(hbao.fullSize); }
ivec2 hbaoQuarterSize() { return ivec2(hbao.quarterSize); }

// Per-tile classification. View depths are kept as order-preserving uint keys so that atomicMin
// and atomicMax find a tile's nearest and farthest depth; a tile without geometry keeps the reset
// values (nearest 0xffffffff).
uint hbaoDepthKey(float z) {
    uint b = floatBitsToUint(z);
    return (b & 0x80000000u) != 0u ? ~b : b | 0x80000000u;
}
float hbaoKeyDepth(uint key) {
    return uintBitsToFloat((key & 0x80000000u) != 0u ? key & 0x7fffffffu : ~key);
}
uint hbaoTileIndex(ivec2 pixel) {
    ivec2 t = clamp(pixel / HBAO_TILE_SIZE, ivec2(0), ivec2(hbao.tileGrid) - 1);
    return uint(t.y) * hbao.tileGrid.x + uint(t.x);
}

// True when no pixel of a tile whose nearest view depth has this key can be occluded: the tile is
// all sky, or beyond DepthThreshold.MaxViewDepth, or its largest projected radius (at the nearest
// depth, after the background/foreground scaling, all monotonic in depth) is under one pixel.
// These are CoarseAO's own per-pixel early-outs, so skipping the tile changes no value.
bool hbaoTileUnoccluded(uint nearestKey) {
    if (nearestKey == 0xffffffffu) return true;
    float z = hbaoKeyDepth(nearestKey);
    if (HBAO_DEPTH_THRESHOLD && z >= hbao.thresholdMaxViewDepth) return true;
    float radiusPixels = hbao.radiusToScreen / (HBAO_ORTHOGRAPHIC ? 1.0 : z);
    if (HBAO_BACKGROUND_AO) radiusPixels = max(radiusPixels, hbao.backgroundRadiusPixels);
    if (HBAO_FOREGROUND_AO) radiusPixels = min(radiusPixels, hbao.foregroundRadiusPixels);
    return radiusPixels < 1.0;
}

// The pixels the coverage counters count: every 16th row, whole, so that a GPU's warp (a row of
// LinearizeDepth's 32x8 groups) or a CPU driver's SIMD vector counts all its pixels or none.
bool hbaoCountsCoverage(ivec2 pixel) { return (pixel.y & 15) == 0; }

// True when no sample of the pixel at view depth z (as its slice stores it) can fall within its
// radius, so that CoarseAO gives it exactly 1: its projected radius is under one pixel (CoarseAO's
// early-out), or the radius is no longer than the distance from the pixel's view position to the
// nearest ray a sample can lie on. A sample is on another texel of the pixel's slice, at least one
// slice texel (4 pixels) away on screen: m = 4 * min(pixel width, pixel height) in view units at
// depth 1. The distance from z * (a, 1) to the ray through (a + d, 1) is at least
// z * |d| / sqrt(1 + |a + d|^2) >= z * m / sqrt(1 + (|a| + m)^2), a bound that grows with |d|;
// orthographic rays are parallel, and the distance is at least m. Source/Reference/CoarseAO.cpp
// holds the same rule, and a test checks that the reference gives 1 wherever it holds.
bool hbaoOutOfReach(ivec2 pixel, float z) {
    float radiusPixels = hbao.radiusToScreen / (HBAO_ORTHOGRAPHIC ? 1.0 : z);
    float scale = 1.0;
    if (HBAO_BACKGROUND_AO) scale = max(1.0, hbao.backgroundRadiusPixels / radiusPixels);
    if (HBAO_FOREGROUND_AO)
        scale *= min(1.0, hbao.foregroundRadiusPixels / (radiusPixels * scale));
    if (radiusPixels * scale < 1.0) return true;
    vec2 texel = 4.0 * abs(hbao.uvToViewScale) * hbao.invFullSize;
    float m = min(texel.x, texel.y);
    float reach2 = m * m;
    if (!HBAO_ORTHOGRAPHIC) {
        vec2 a = (vec2(pixel) + 0.5) * hbao.invFullSize * hbao.uvToViewScale + hbao.uvToViewOffset;
        float spread = length(a) + m;
        reach2 *= z * z / (1.0 + spread * spread);
    }
    return hbao.radiusSquared * scale * scale <= HBAO_OUT_OF_REACH_MARGIN * reach2;
}

// Input normals: canonical view normal from the texel; a zero normal faces the camera.
vec3 hbaoDecodeNormal(vec3 texel) {
    vec3 n = texel * hbao.normalDecodeScale + hbao.normalDecodeBias;
    vec3 v = vec3(dot(hbao.normalRow0, n), dot(hbao.normalRow1, n),
                  dot(hbao.normalRow2, n));
    float len = length(v);
    return len > 0.0 ? v / len : vec3(0.0, 0.0, -1.0);
}

#endif

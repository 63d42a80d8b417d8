// The constant layout shared by the C++ core and every GLSL shader: one definition, compiled as
// C++ by the core (which fills it, Source/Core/FrameConstants.cpp) and as GLSL by the shaders
// (which read it as a std140 uniform block, by member name). Members are ordered so that std140
// puts each where C++ does without padding rules: every vec3 and every pair of vec2 starts a
// 16-byte row; a test compares the offsets glslang reports with offsetof.
#ifndef HBAO_SHARED_H
#define HBAO_SHARED_H

#ifdef __cplusplus
#include <cstdint>
namespace hbao::shader {
using uint = uint32_t;
struct vec2 {
    float x, y;
};
struct vec3 {
    float x, y, z;
};
struct vec4 {
    float x, y, z, w;
};
struct uvec2 {
    uint32_t x, y;
};
#define HBAO_STRUCT(name) struct alignas(16) name
#else
#define HBAO_STRUCT(name) struct name
#endif

#define HBAO_SLICE_COUNT 16
#define HBAO_DIRECTION_COUNT 8
// Per-tile classification works on tiles of 32x32 full-resolution pixels: exactly one 8x8
// workgroup of each quarter-resolution slice.
#define HBAO_TILE_SIZE 32
// Workgroups. Full-resolution passes take HBAO_GROUP_SIZE square groups; CoarseAO takes 8x8
// texels of HBAO_COARSE_GROUP_SLICES slices, so one group still covers exactly one tile of each of
// its slices. Groups of 256 threads rather than 64: a pass with little work a pixel (sky, the
// second blur axis) is bound by how fast the GPU starts groups, not by its memory (H100, 1080p:
// 23 us a pass of 8x8 groups however little they do).
#define HBAO_GROUP_SIZE 16
// LinearizeDepth's groups: 32x8 pixels, a tile wide (one tile per group still, so one atomic per
// group). It reads the application's depth buffer, and an H100 read a D32_SFLOAT depth image at
// 3840x2160 3.4 times slower in 16x16 groups than in 32x8 or 64x4 ones (0.106 against 0.037 and
// 0.033 ms for a plain copy; an R32F colour image read as fast in 16x16 groups): the depth
// layout favours wide rows (Tests/Benchmarks/Results/pass_profile.md).
#define HBAO_LINEARIZE_GROUP_X 32
#define HBAO_LINEARIZE_GROUP_Y 8
// The blur passes' groups. The one-pass blur (BlurXY) blurs along x every row of its group's
// tile, the group's and the 2 x 4 apron rows that its y taps read: 1.5 x-blurred values a pixel
// in 16x16 groups, 1.25 in 8x32 ones. Even so 8x32 groups made BlurXY 5 % slower at 3840x2160 on
// an H200, though 3 % and 4 % faster at 960x540 and 1080p
// (Tests/Benchmarks/Results/pass_profile.md, thirteenth round). The two-pass blur runs the same
// module, so its groups take the same shape.
#define HBAO_BLUR_GROUP_X 16
#define HBAO_BLUR_GROUP_Y 16
// The most full-resolution pixels a projected radius reaches (Source/Core/FrameSetup.h says why).
#define HBAO_MAX_RADIUS_PIXELS 4194304.0
#define HBAO_COARSE_GROUP_SLICES 4
// The coverage counters LinearizeDepth keeps after the tile ranges (words 2 * tileCount on of the
// tile buffer), over every 16th row (hbaoCountsCoverage): covered pixels, and covered pixels
// no sample can reach (hbaoOutOfReach), in HBAO_COVERAGE_BANKS pairs that tiles add to in turn,
// since every group adding to one pair serialised them (an H200 at 4K: LinearizeDepth 0.052 ->
// 0.068 ms). The backends copy the HBAO_COVERAGE_WORDS words out at the end of a call for
// CoverageReport, which sums the banks.
#define HBAO_COVERAGE_COVERED 0
#define HBAO_COVERAGE_OUT_OF_REACH 1
#define HBAO_COVERAGE_BANKS 32
#define HBAO_COVERAGE_WORDS (2 * HBAO_COVERAGE_BANKS)
// A pixel is out of reach when its effective radius squared is at most this share of the
// squared distance to the nearest ray a sample can take: the margin keeps FP32 rounding from
// claiming a pixel that a sample could just reach.
#define HBAO_OUT_OF_REACH_MARGIN 0.999

// One slice's jitter: its directions rotated by an angle, its steps started at an offset. The
// rotated directions come from the core (Source/Core/Jitter.h), two to a row: (x, y) of direction
// 2k, then of 2k + 1 in row k; a shader does not rebuild them with cos and sin per pixel.
HBAO_STRUCT(HBAOSliceJitter) {
    vec4 directionPairs[HBAO_DIRECTION_COUNT / 2];
    float startOffset;  // in steps, [0, 1)
    float padding0;
    float padding1;
    float padding2;
};

// Per-call constants. Booleans are not here: they are specialisation constants (Vulkan) or
// defines (GL), so a feature that is off costs nothing.
HBAO_STRUCT(HBAOFrameConstants) {
    // The viewport: its size, a slice's (a quarter of it, rounded up), and its origin in the
    // textures.
    vec2 fullSize;
    vec2 invFullSize;
    vec2 quarterSize;
    vec2 invQuarterSize;
    uvec2 viewportOrigin;
    uint outputSampleCount;
    uint stepCount;

    // Hardware depth d -> d' = (d - depthRangeMin) * invDepthRangeSpan -> view depth. The
    // linearisation is expanded around the far end: depthScale * (d' - skyDepth) + depthAtSky
    // (ProjectionInfo). Sky where skySign * d' >= skyThreshold (skySign * skyDepth).
    float depthScale;
    float depthAtSky;
    float depthRangeMin;
    float invDepthRangeSpan;
    float skySign;
    float skyThreshold;
    float farViewDepth;  // view-depth inputs at or beyond it are sky
    float minViewDepth;  // the smallest valid view depth (orthographic: unbounded)
    // Canonical view position of uv at depth z: (uv * uvToViewScale + uvToViewOffset) * z.
    vec2 uvToViewScale;
    vec2 uvToViewOffset;

    // The estimator.
    float radiusSquared;  // R^2, view-space units
    float invRadiusSquared;
    float radiusToScreen;  // radius in pixels = radiusToScreen / z (orthographic: / 1)
    float bias;
    float smallScaleWeight;  // SmallScaleAO * 2 / (1 - bias)
    float largeScaleWeight;  // LargeScaleAO / (1 - bias)
    float powerExponent;
    float sampleWeight;            // 1 / (HBAO_DIRECTION_COUNT * StepCount)
    float backgroundRadiusPixels;  // the least radius in pixels, with BackgroundAO
    float foregroundRadiusPixels;  // the most, with ForegroundAO
    float thresholdMaxViewDepth;   // DepthThreshold: no AO from this view depth on
    float thresholdSharpness;

    // The blur.
    float blurFalloff;  // 1 / (2 sigma^2), sigma = (radius + 1) / 2
    float blurSharpness;
    float blurForegroundSharpness;  // at and before profileForegroundDepth
    float blurRadius;
    float profileForegroundDepth;
    float profileBackgroundDepth;
    float profileInvSpan;  // 1 / (background - foreground); 0 without the profile
    float padding0;

    // Input normals: canonical view normal = normalize(rows * (texel * scale + bias)).
    vec3 normalRow0;
    float normalDecodeScale;
    vec3 normalRow1;
    float normalDecodeBias;
    vec3 normalRow2;
    float padding1;

    vec4 blendConstant;  // the custom blend state's constant colour
    uvec2 tileGrid;      // tiles in x and y (HBAO_TILE_SIZE full-resolution pixels square)
    uint tileCount;
    uint padding2;
    HBAOSliceJitter sliceJitter[HBAO_SLICE_COUNT];
};

#ifdef __cplusplus
}  // namespace hbao::shader
#endif
#undef HBAO_STRUCT

#endif  // HBAO_SHARED_H

// The constant layout shared by the C++ core and every GLSL shader: one definition, compiled as
// C++ by the core (which fills it) and as GLSL by the shaders (which read it as a std140 uniform
// block). Every member is a 16-byte vector so std140 and C++ agree without padding rules; a test
// compares the offsets glslang reports with offsetof.
#ifndef HBAO_SHARED_H
#define HBAO_SHARED_H

#ifdef __cplusplus
#include <cstdint>
namespace hbao::shader {
struct vec4 {
    float x, y, z, w;
};
struct uvec4 {
    uint32_t x, y, z, w;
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
#define HBAO_COARSE_GROUP_SLICES 4

// Per-call constants. Booleans are not here: they are specialisation constants (Vulkan) or
// defines (GL), so a feature that is off costs nothing.
HBAO_STRUCT(HBAOFrameConstants) {
    vec4 fullResolution;     // width, height, 1/width, 1/height of the viewport
    vec4 quarterResolution;  // ceil(width/4), ceil(height/4) and their inverses
    uvec4 viewportOrigin;    // x, y of the viewport in the textures; output sample count; steps
    vec4 depthLinearize;     // scale, value at d' = skyDepth (see ProjectionInfo), range min,
                             // 1/(max - min)
    vec4 depthSky;           // skySign, skySign * skyDepth: sky when skySign * d' >= .y;
                             // far-plane view depth; smallest valid view depth
    vec4 uvToView;           // scale x, scale y, offset x, offset y
    vec4 aoRadius;           // R^2, 1/R^2, radius-to-screen, bias
    vec4 aoWeights;          // small-scale weight, large-scale weight, power exponent,
                             // 1 / (8 * StepCount)
    vec4 aoDepthScaling;     // background radius px, foreground radius px, threshold max depth,
                             // threshold sharpness
    vec4 blur;               // falloff 1/(2 sigma^2), sharpness, foreground sharpness, radius
    vec4 blurProfile;        // foreground depth, background depth, 1/(background - foreground)
    vec4 normalMatrix0;      // rows of the world-to-canonical-view 3x3; .w: decode scale
    vec4 normalMatrix1;      // .w: decode bias
    vec4 normalMatrix2;
    vec4 blendConstant;                  // custom blend constant colour
    uvec4 tiles;  // tiles in x and y (HBAO_TILE_SIZE full-res pixels square), tile count, 0
    vec4 sliceJitter[HBAO_SLICE_COUNT];  // cos, sin of the rotation, start offset, 0
};

#ifdef __cplusplus
}  // namespace hbao::shader
#endif
#undef HBAO_STRUCT

#endif  // HBAO_SHARED_H

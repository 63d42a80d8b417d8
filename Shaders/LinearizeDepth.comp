// LinearizeDepth: hardware or view depths -> canonical view depths (FP32), both layers. Sky,
// far-plane, NaN and infinite depths become +infinity.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "HBAOCommon.glsl"
#include "HBAOInputs.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 1) uniform HBAO_INPUT_SAMPLER inputDepth;
layout(set = 0, binding = 2) uniform HBAO_INPUT_SAMPLER inputSecondDepth;
layout(set = 0, binding = 6) uniform writeonly image2DArray viewDepth;
// Tile depth ranges: nearest keys in [0, tiles), farthest in [tiles, 2 tiles); reset before.
layout(std430, set = 0, binding = 8) buffer TileRanges { uint tileRange[]; };

shared uint groupNearest, groupFarthest;

float hbaoLinearize(float d) {
    if (HBAO_DEPTH_TYPE == 2) {
        bool behind = !HBAO_ORTHOGRAPHIC && !(d > 0.0);
        return (!(abs(d) < HBAO_SKY) || behind || !(d < hbao.depthSky.z)) ? HBAO_SKY : d;
    }
    if (!(abs(d) < HBAO_SKY)) return HBAO_SKY;  // NaN or infinite
    // Sky is decided on the stored depth, so a cleared buffer is sky exactly.
    float normalized = (d - hbao.depthLinearize.z) * hbao.depthLinearize.w;
    if (hbao.depthSky.x * normalized >= hbao.depthSky.y) return HBAO_SKY;
    // Expanded around the far end (d' = skyDepth = depthSky.x * depthSky.y) to avoid cancellation.
    float pivot = hbao.depthSky.x * hbao.depthSky.y;
    float linear = hbao.depthLinearize.x * (normalized - pivot) + hbao.depthLinearize.y;
    float z = HBAO_ORTHOGRAPHIC ? linear : (linear > 0.0 ? 1.0 / linear : HBAO_SKY);
    if (!HBAO_ORTHOGRAPHIC && !(z > 0.0)) return HBAO_SKY;
    return hbaoIsSky(z) ? HBAO_SKY : z;
}

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    bool inside = all(lessThan(p, hbaoFullSize()));
    if (gl_LocalInvocationIndex == 0u) {
        groupNearest = 0xffffffffu;
        groupFarthest = 0u;
    }
    barrier();
    if (inside) {
        ivec2 source = p + hbaoViewportOrigin();
        float z = hbaoLinearize(HBAO_FETCH_INPUT(inputDepth, source).r);
        imageStore(viewDepth, ivec3(p, 0), vec4(z));
        if (HBAO_DUAL_LAYER) {
            float second = HBAO_FETCH_INPUT(inputSecondDepth, source).r;
            imageStore(viewDepth, ivec3(p, 1), vec4(hbaoLinearize(second)));
        }
        if (HBAO_RENDER_MASK == 0 && !hbaoIsSky(z)) {
            atomicMin(groupNearest, hbaoDepthKey(z));
            atomicMax(groupFarthest, hbaoDepthKey(z));
        }
    }
    barrier();
    // An 8x8 group lies inside one 32x32 tile: one global atomic per group.
    if (HBAO_RENDER_MASK == 0 && gl_LocalInvocationIndex == 0u && groupNearest != 0xffffffffu) {
        uint tile = hbaoTileIndex(p);
        atomicMin(tileRange[tile], groupNearest);
        atomicMax(tileRange[hbao.tiles.z + tile], groupFarthest);
    }
}

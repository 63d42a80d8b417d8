// Classic HBAO, the benchmark baseline: full resolution, a per-pixel random rotation and start
// offset, the same 8 directions x StepCount steps and the same term, every sample read from the
// application's depth buffer and linearised on the fly. No deinterleaving, no blur.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "HBAOCommon.glsl"

// The same workgroups as HBAO+'s full-resolution passes, so neither side is timed at a worse size.
layout(local_size_x = HBAO_GROUP_SIZE, local_size_y = HBAO_GROUP_SIZE) in;
layout(set = 0, binding = 1) uniform sampler2D inputDepth;
layout(set = 0, binding = 7, rgba8) uniform writeonly image2D outputImage;

float viewDepthAt(ivec2 p) {
    p = clamp(p, ivec2(0), hbaoFullSize() - 1);
    float d = texelFetch(inputDepth, p, 0).r;
    float n = (d - hbao.depthRangeMin) * hbao.invDepthRangeSpan;
    if (hbao.skySign * n >= hbao.skyThreshold) return HBAO_SKY;
    float pivot = hbao.skySign * hbao.skyThreshold;
    float linear = hbao.depthScale * (n - pivot) + hbao.depthAtSky;
    return linear > 0.0 ? 1.0 / linear : HBAO_SKY;
}

uint hash(uint x) {
    x ^= x >> 16; x *= 0x7feb352du; x ^= x >> 15; x *= 0x846ca68bu; x ^= x >> 16;
    return x;
}

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, hbaoFullSize()))) return;
    float z = viewDepthAt(p);
    float ao = 1.0;
    if (!hbaoIsSky(z)) {
        vec3 c = hbaoViewPosition(p, z);
        vec3 r = hbaoViewPosition(p + ivec2(1, 0), viewDepthAt(p + ivec2(1, 0))) - c;
        vec3 l = c - hbaoViewPosition(p - ivec2(1, 0), viewDepthAt(p - ivec2(1, 0)));
        vec3 d = hbaoViewPosition(p + ivec2(0, 1), viewDepthAt(p + ivec2(0, 1))) - c;
        vec3 u = c - hbaoViewPosition(p - ivec2(0, 1), viewDepthAt(p - ivec2(0, 1)));
        vec3 n = normalize(cross(dot(l, l) < dot(r, r) ? l : r, dot(u, u) < dot(d, d) ? u : d));
        if (dot(n, c) > 0.0) n = -n;
        float radiusPixels = hbao.radiusToScreen / z;
        if (radiusPixels >= 1.0) {
            uint h = hash(uint(p.x) + 4099u * uint(p.y));
            float rotation = float(h & 0xffffu) / 65536.0 * 6.2831853 / 8.0;
            float start = float(h >> 16) / 65536.0;
            float stepSize = radiusPixels / float(HBAO_STEP_COUNT + 1);
            float sum = 0.0;
            for (int dir = 0; dir < 8; ++dir) {
                float a = 6.2831853 * float(dir) / 8.0 + rotation;
                vec2 direction = vec2(cos(a), sin(a));
                float ray = 1.0 + start * stepSize;
                for (int s = 0; s < HBAO_STEP_COUNT; ++s, ray += stepSize) {
                    ivec2 sp = p + ivec2(round(ray * direction));
                    float sz = viewDepthAt(sp);
                    if (hbaoIsSky(sz)) continue;
                    vec3 v = hbaoViewPosition(sp, sz) - c;
                    float v2 = dot(v, v);
                    sum += clamp(dot(n, v) * inversesqrt(v2) - hbao.bias, 0.0, 1.0) *
                           clamp(1.0 - v2 * hbao.invRadiusSquared, 0.0, 1.0);
                }
            }
            ao = clamp(1.0 - 2.0 * sum * hbao.largeScaleWeight * hbao.sampleWeight, 0.0, 1.0);
        }
    }
    imageStore(outputImage, p, vec4(pow(ao, hbao.powerExponent)));
}

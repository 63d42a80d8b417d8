// BlurX / BlurY: the cross-bilateral blur along HBAO_BLUR_AXIS. The r = 1 tap on each side gives
// the depth slope there, so sloped surfaces are not treated as edges; sky taps get no weight.
// The second axis applies the power exponent and writes the output.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "HBAOOutput.glsl"

layout(HBAO_SAMPLED(BLURRED_X)) uniform sampler2D blurredX;  // read by BlurY
layout(HBAO_SAMPLED(SLICE_AO)) uniform sampler2DArray sliceAO;  // read by BlurX
layout(HBAO_SAMPLED(VIEW_DEPTH)) uniform sampler2DArray viewDepth;
#ifndef HBAO_FRAGMENT
layout(local_size_x = HBAO_GROUP_SIZE, local_size_y = HBAO_GROUP_SIZE) in;
layout(HBAO_STORAGE(BLURRED_X_OUT)) uniform writeonly image2D blurredXOut;  // BlurX's result
layout(HBAO_STORAGE(FINAL_AO_OUT)) uniform writeonly image2D finalAOOut;  // BlurY's, for a composite
layout(std430, HBAO_TILE_BUFFER) readonly buffer TileRanges { uint tileRange[]; };
#endif

// Every tap within the blur radius lies in an unoccluded tile: all AO is exactly 1, and so is the
// weighted mean.
bool hbaoBlurSkippable(ivec2 p, ivec2 axis) {
#ifdef HBAO_FRAGMENT
    return false;  // no tile classification on the fragment path
#else
    return hbaoTileUnoccluded(tileRange[hbaoTileIndex(p)]) &&
           hbaoTileUnoccluded(tileRange[hbaoTileIndex(p - HBAO_BLUR_RADIUS * axis)]) &&
           hbaoTileUnoccluded(tileRange[hbaoTileIndex(p + HBAO_BLUR_RADIUS * axis)]);
#endif
}

// BlurX reinterleaves as it reads: pixel (x, y) is texel (x/4, y/4) of slice (x%4) + 4 (y%4).
float hbaoAOAt(ivec2 t) {
    if (HBAO_BLUR_AXIS == 0) return texelFetch(sliceAO, ivec3(t >> 2, (t.x & 3) + 4 * (t.y & 3)), 0).r;
    return texelFetch(blurredX, t, 0).r;
}

// The blurred AO of viewport pixel p, before the power exponent.
float hbaoBlurredAO(ivec2 p) {
    ivec2 size = hbaoFullSize();
    ivec2 axis = HBAO_BLUR_AXIS == 0 ? ivec2(1, 0) : ivec2(0, 1);
    float z0 = texelFetch(viewDepth, ivec3(p, 0), 0).r;
    float result = 1.0;
    if (!hbaoIsSky(z0) && !hbaoBlurSkippable(p, axis)) {
        float sharpness = hbao.blurSharpness;
        if (HBAO_SHARPNESS_PROFILE) {
            float t = clamp((z0 - hbao.profileForegroundDepth) * hbao.profileInvSpan, 0.0, 1.0);
            sharpness = mix(hbao.blurForegroundSharpness, hbao.blurSharpness, t);
        }
        float total = hbaoAOAt(p), weights = 1.0;
        for (int side = -1; side <= 1; side += 2) {
            float z1 = texelFetch(viewDepth, ivec3(clamp(p + side * axis, ivec2(0), size - 1), 0), 0).r;
            float slope = hbaoIsSky(z1) ? 0.0 : z1 - z0;
            for (int r = 1; r <= HBAO_BLUR_RADIUS; ++r) {
                ivec2 t = clamp(p + side * r * axis, ivec2(0), size - 1);
                float z = texelFetch(viewDepth, ivec3(t, 0), 0).r;
                if (hbaoIsSky(z)) continue;
                float delta = (z - slope * float(r) - z0) * sharpness;
                float w = exp2(-float(r * r) * hbao.blurFalloff - delta * delta);
                total += w * hbaoAOAt(t);
                weights += w;
            }
        }
        result = total / weights;
    }
    return result;
}

#ifdef HBAO_FRAGMENT
// BlurX draws into its target; BlurY into the application's framebuffer over the viewport.
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy) - (HBAO_WRITE_OUTPUT ? hbaoViewportOrigin() : ivec2(0));
    float result = hbaoBlurredAO(p);
    hbaoWriteOutput(p, vec3(HBAO_WRITE_OUTPUT ? pow(result, hbao.powerExponent) : result), false);
}
#else
void main() {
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

// ReinterleaveAO: the 16 slices back to full resolution. Without blur it writes the output with
// the power exponent and the blend mode.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "HBAOOutput.glsl"

layout(HBAO_SAMPLED(SLICE_AO)) uniform sampler2DArray sliceAO;

#ifdef HBAO_FRAGMENT
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy) - (HBAO_WRITE_OUTPUT ? hbaoViewportOrigin() : ivec2(0));
    float value = texelFetch(sliceAO, ivec3(p >> 2, (p.x & 3) + 4 * (p.y & 3)), 0).r;
    hbaoWriteOutput(p, vec3(HBAO_WRITE_OUTPUT ? pow(value, hbao.powerExponent) : value), false);
}
#else
layout(local_size_x = HBAO_GROUP_SIZE, local_size_y = HBAO_GROUP_SIZE) in;
layout(HBAO_STORAGE(FINAL_AO_OUT)) uniform writeonly image2D ao;  // the AO target, for a composite

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, hbaoFullSize()))) return;
    float value = texelFetch(sliceAO, ivec3(p >> 2, (p.x & 3) + 4 * (p.y & 3)), 0).r;
    if (HBAO_WRITE_OUTPUT) {
        hbaoWriteOutput(p, vec3(pow(value, hbao.powerExponent)), false);
    } else {
        imageStore(ao, p, vec4(value));
    }
}
#endif

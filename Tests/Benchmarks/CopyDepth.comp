// The bandwidth floor: read the depth buffer once and write the output once.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "HBAOCommon.glsl"

// The same workgroups as HBAO+'s full-resolution passes, so neither side is timed at a worse size.
layout(local_size_x = HBAO_GROUP_SIZE, local_size_y = HBAO_GROUP_SIZE) in;
layout(set = 0, binding = 1) uniform sampler2D inputDepth;
layout(set = 0, binding = 7, rgba8) uniform writeonly image2D outputImage;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, hbaoFullSize()))) return;
    imageStore(outputImage, p, vec4(texelFetch(inputDepth, p, 0).r));
}

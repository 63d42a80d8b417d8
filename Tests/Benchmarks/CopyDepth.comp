// The bandwidth floor: read the depth buffer once and write the output once.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "HBAOCommon.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 1) uniform sampler2D inputDepth;
layout(set = 0, binding = 7, rgba8) uniform writeonly image2D outputImage;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, hbaoFullSize()))) return;
    imageStore(outputImage, p, vec4(texelFetch(inputDepth, p, 0).r));
}

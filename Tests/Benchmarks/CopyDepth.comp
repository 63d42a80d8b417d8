// The bandwidth floor: read the depth buffer once and write the output once.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "HBAOCommon.glsl"

// The floor study (Tests/Benchmarks/PassProfile) compiles variants of it: another output format
// (HBAO_COPY_OUTPUT_FORMAT), group shape (HBAO_COPY_GROUP_X, _Y) or pixels per thread
// (HBAO_COPY_PIXELS_PER_THREAD, a thread's pixels one group width apart so that a warp's
// accesses stay contiguous). The benchmark's floor is the default: the workgroups of
// LinearizeDepth, the pass that reads the application's depth buffer (a depth image reads far
// slower in 16x16 groups at 3840x2160 on an H100: HBAOShared.h), so neither side is timed at a
// worse shape.
#ifndef HBAO_COPY_OUTPUT_FORMAT
#define HBAO_COPY_OUTPUT_FORMAT rgba8
#endif
#ifndef HBAO_COPY_GROUP_X
#define HBAO_COPY_GROUP_X HBAO_LINEARIZE_GROUP_X
#endif
#ifndef HBAO_COPY_GROUP_Y
#define HBAO_COPY_GROUP_Y HBAO_LINEARIZE_GROUP_Y
#endif
#ifndef HBAO_COPY_PIXELS_PER_THREAD
#define HBAO_COPY_PIXELS_PER_THREAD 1
#endif
layout(local_size_x = HBAO_COPY_GROUP_X, local_size_y = HBAO_COPY_GROUP_Y) in;
layout(set = 0, binding = 1) uniform sampler2D inputDepth;
layout(set = 0, binding = 7, HBAO_COPY_OUTPUT_FORMAT) uniform writeonly image2D outputImage;

void main() {
    ivec2 base = ivec2(gl_WorkGroupID.x * HBAO_COPY_GROUP_X * HBAO_COPY_PIXELS_PER_THREAD +
                           gl_LocalInvocationID.x,
                       gl_GlobalInvocationID.y);
    for (int k = 0; k < HBAO_COPY_PIXELS_PER_THREAD; ++k) {
        ivec2 p = base + ivec2(k * HBAO_COPY_GROUP_X, 0);
        if (any(greaterThanEqual(p, hbaoFullSize()))) return;
        imageStore(outputImage, p, vec4(texelFetch(inputDepth, p, 0).r));
    }
}

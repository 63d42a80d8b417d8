// DeinterleaveDepth: 16 quarter-resolution slices per layer; slice i + 4j holds pixel
// (4x + i, 4y + j). Texels past the image edge hold the nearest image pixel. The target's format
// (R16F or R32F) is the depth storage.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "HBAOCommon.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = HBAO_COARSE_GROUP_SLICES) in;
layout(HBAO_BINDING(4)) uniform sampler2DArray viewDepth;
layout(HBAO_IMAGE_BINDING(6, 6)) uniform writeonly image2DArray sliceDepth;

void main() {
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(id.xy, hbaoQuarterSize()))) return;
    int slice = id.z;
    ivec2 full = min(4 * id.xy + ivec2(slice & 3, slice >> 2), hbaoFullSize() - 1);
    imageStore(sliceDepth, ivec3(id.xy, slice),
               vec4(hbaoSliceDepth(texelFetch(viewDepth, ivec3(full, 0), 0).r)));
    if (HBAO_DUAL_LAYER) {
        imageStore(sliceDepth, ivec3(id.xy, slice + 16),
                   vec4(hbaoSliceDepth(texelFetch(viewDepth, ivec3(full, 1), 0).r)));
    }
}

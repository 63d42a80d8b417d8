// ReconstructNormals: the normals debug view's normals (the AO pass rebuilds its own inline).
#version 450
#extension GL_GOOGLE_include_directive : require
#include "HBAONormals.glsl"

layout(HBAO_SAMPLED(VIEW_DEPTH)) uniform sampler2DArray viewDepth;

#ifdef HBAO_FRAGMENT
layout(location = 0) out vec4 hbaoNormal;
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    float z = texelFetch(viewDepth, ivec3(p, 0), 0).r;
    hbaoNormal = vec4(hbaoReconstructNormal(viewDepth, p, z), 0.0);
}
#else
layout(local_size_x = HBAO_GROUP_SIZE, local_size_y = HBAO_GROUP_SIZE) in;
layout(HBAO_STORAGE(NORMALS_OUT)) uniform writeonly image2D normals;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, hbaoFullSize()))) return;
    float z = texelFetch(viewDepth, ivec3(p, 0), 0).r;
    imageStore(normals, p, vec4(hbaoReconstructNormal(viewDepth, p, z), 0.0));
}
#endif

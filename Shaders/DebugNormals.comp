// DebugNormals: the view-space normals the AO pass uses, as n * 0.5 + 0.5 or one component.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "HBAOInputs.glsl"
#include "HBAOOutput.glsl"

#ifndef HBAO_FRAGMENT
layout(local_size_x = HBAO_GROUP_SIZE, local_size_y = HBAO_GROUP_SIZE) in;
#endif
layout(HBAO_SAMPLED(INPUT_NORMALS)) uniform HBAO_INPUT_SAMPLER inputNormals;
layout(HBAO_SAMPLED(NORMALS)) uniform sampler2D reconstructedNormals;
#ifndef HBAO_FRAGMENT
// Where the colours go when the graphics composite writes the output (a D3D backend's
// multisampled output): the composite draws them from there, viewport-relative.
layout(HBAO_STORAGE(FINAL_AO_OUT)) uniform writeonly image2D debugColours;
#endif

void main() {
#ifdef HBAO_FRAGMENT
    ivec2 p = ivec2(gl_FragCoord.xy) - hbaoViewportOrigin();
#else
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, hbaoFullSize()))) return;
#endif
    vec3 n = HBAO_INPUT_NORMALS
                 ? hbaoDecodeNormal(HBAO_FETCH_INPUT(inputNormals, p + hbaoViewportOrigin()).rgb)
                 : texelFetch(reconstructedNormals, p, 0).xyz;
    vec3 e = n * 0.5 + 0.5;
    vec3 colour = HBAO_RENDER_MASK == 2 ? e.xxx
                : HBAO_RENDER_MASK == 3 ? e.yyy
                : HBAO_RENDER_MASK == 4 ? e.zzz : e;
#ifndef HBAO_FRAGMENT
    if (!HBAO_WRITE_OUTPUT) {
        imageStore(debugColours, p, vec4(colour, 1.0));
        return;
    }
#endif
    hbaoWriteOutput(p, colour, true);
}

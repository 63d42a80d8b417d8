// Composite: the graphics pass for what compute cannot write (a custom blend state; on D3D, which
// has no multisampled UAVs, every multisampled output). The source colour is (AO, AO, AO, AO), or
// for a debug view the normal's colours the DebugNormals pass left in the target; the pipeline's
// blend state does the rest, in every sample.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "HBAOCommon.glsl"

layout(HBAO_SAMPLED(FINAL_AO)) uniform sampler2D finalAO;
layout(location = 0) out vec4 colour;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy) - hbaoViewportOrigin();
    vec4 texel = texelFetch(finalAO, p, 0);
    // The AO target holds the value before the power exponent, as the blur leaves it.
    colour = HBAO_RENDER_MASK != 0 ? vec4(texel.rgb, 1.0) : vec4(pow(texel.r, hbao.powerExponent));
}

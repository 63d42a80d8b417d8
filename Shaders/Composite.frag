// Composite: the graphics pass for what compute cannot write, a custom blend state. The source
// colour is (AO, AO, AO, AO); the pipeline's blend state does the rest, in every sample.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "HBAOCommon.glsl"

layout(HBAO_SAMPLED(FINAL_AO)) uniform sampler2D finalAO;
layout(location = 0) out vec4 colour;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy) - hbaoViewportOrigin();
    // The AO target holds the value before the power exponent, as the blur leaves it.
    colour = vec4(pow(texelFetch(finalAO, p, 0).r, hbao.powerExponent));
}

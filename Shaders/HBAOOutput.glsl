// Writing the result to the application's output image with the blend mode. The image format is
// a compile-time qualifier (HBAO_OUTPUT_FORMAT), since overwriting RGB keeps alpha and so reads
// the destination; HBAO_OUTPUT_MS selects a multisampled output, written in every sample.
#ifndef HBAO_OUTPUT_GLSL
#define HBAO_OUTPUT_GLSL

#include "HBAOCommon.glsl"

#ifndef HBAO_OUTPUT_FORMAT
#define HBAO_OUTPUT_FORMAT rgba8
#endif

#ifdef HBAO_FRAGMENT
// The fragment path writes the output as the colour of a full-screen draw into the application's
// framebuffer; the GL blend state does the blend mode (and every sample of an MSAA target).
layout(location = 0) out vec4 hbaoFragmentColour;
void hbaoWriteOutput(ivec2 pixel, vec3 colour, bool debugView) {
    hbaoFragmentColour = vec4(colour, 1.0);
}
#elif defined(HBAO_OUTPUT_MS)
layout(HBAO_STORAGE(OUTPUT), HBAO_OUTPUT_FORMAT) uniform coherent image2DMS hbaoOutput;
#else
layout(HBAO_STORAGE(OUTPUT), HBAO_OUTPUT_FORMAT) uniform coherent image2D hbaoOutput;
#endif

vec4 hbaoBlend(vec4 destination, vec3 colour, bool debugView) {
    if (debugView || HBAO_BLEND_MODE == 0) return vec4(colour, destination.a);
    return vec4(destination.rgb * colour, destination.a);
}

#ifndef HBAO_FRAGMENT
// pixel is viewport-relative. Multiplying by an AO of exactly 1 leaves the destination as it is,
// so in that mode such a pixel (every pixel of the sky and of other unoccluded regions) is neither
// read nor written.
void hbaoWriteOutput(ivec2 pixel, vec3 colour, bool debugView) {
    if (!debugView && HBAO_BLEND_MODE == 1 && all(equal(colour, vec3(1.0)))) return;
    ivec2 p = pixel + hbaoViewportOrigin();
#ifdef HBAO_OUTPUT_MS
    for (int s = 0; s < HBAO_OUTPUT_SAMPLES; ++s)
        imageStore(hbaoOutput, p, s, hbaoBlend(imageLoad(hbaoOutput, p, s), colour, debugView));
#elif defined(HBAO_PROFILE_STORE_ONLY)
    // Profiling only (Tests/Benchmarks/PassProfile): the cost of reading the destination.
    imageStore(hbaoOutput, p, vec4(colour, 1.0));
#else
    imageStore(hbaoOutput, p, hbaoBlend(imageLoad(hbaoOutput, p), colour, debugView));
#endif
}
#endif

#endif

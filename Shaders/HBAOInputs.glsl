// The application's input textures. Their sampler type (single or multisampled) is a compile-time
// choice, HBAO_MSAA_INPUT; multisampled inputs are read at sample 0.
#ifndef HBAO_INPUTS_GLSL
#define HBAO_INPUTS_GLSL

#ifdef HBAO_MSAA_INPUT
#define HBAO_INPUT_SAMPLER sampler2DMS
#define HBAO_FETCH_INPUT(tex, p) texelFetch(tex, p, 0)
#else
#define HBAO_INPUT_SAMPLER sampler2D
#define HBAO_FETCH_INPUT(tex, p) texelFetch(tex, p, 0)
#endif

#endif

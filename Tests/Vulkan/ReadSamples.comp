// Test helper: reads every sample of a multisampled image into a buffer (texel-major, RGBA).
#version 450
layout(local_size_x = 8, local_size_y = 8) in;
layout(push_constant) uniform Size { ivec4 size; };  // width, height, samples
layout(binding = 0) uniform sampler2DMS source;
layout(std430, binding = 1) writeonly buffer Destination { vec4 values[]; };

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, size.xy))) return;
    for (int s = 0; s < size.z; ++s) values[(p.y * size.x + p.x) * size.z + s] = texelFetch(source, p, s);
}

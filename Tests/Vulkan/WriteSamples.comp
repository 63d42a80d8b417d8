// Test helper: fills every sample of a multisampled storage image from a buffer (texel-major:
// the samples of one texel adjacent), so that tests can give the backend multisampled inputs
// whose samples differ.
#version 450
layout(local_size_x = 8, local_size_y = 8) in;
layout(push_constant) uniform Size { ivec4 size; };  // width, height, samples, channels
layout(std430, binding = 0) readonly buffer Source { float values[]; };
layout(binding = 1) uniform writeonly image2DMS destination;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, size.xy))) return;
    for (int s = 0; s < size.z; ++s) {
        int base = ((p.y * size.x + p.x) * size.z + s) * size.w;
        vec4 v = vec4(values[base], size.w > 1 ? values[base + 1] : 0.0,
                      size.w > 2 ? values[base + 2] : 0.0, size.w > 3 ? values[base + 3] : 1.0);
        imageStore(destination, p, s, v);
    }
}

#version 330 core
// OGRE's full-screen quad; worldViewProj carries the render texture's flip.
in vec4 vertex;
in vec2 uv0;
uniform mat4 worldViewProj;
out vec2 uv;

void main() {
    gl_Position = worldViewProj * vertex;
    uv = uv0;
}

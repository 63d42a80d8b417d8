#version 330 core
in vec4 vertex;
in vec3 normal;
uniform mat4 worldViewProj;
out vec3 worldNormal;

void main() {
    gl_Position = worldViewProj * vertex;
    worldNormal = normal;  // the courtyard's vertices are in world space
}

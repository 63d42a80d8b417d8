#version 450 core
// The GL twin of Scene.vert: world-space vertices (the loader flattened the node hierarchy), so
// the only transform is the camera's. Scene.vert's push constants are plain uniforms here, at
// explicit locations (GLSceneRenderer.cpp sets them per draw).
layout(location = 0) uniform mat4 viewProjection;

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 0) out vec3 outWorldPosition;
layout(location = 1) out vec3 outWorldNormal;

void main() {
    outWorldPosition = inPosition;
    outWorldNormal = inNormal;
    gl_Position = viewProjection * vec4(inPosition, 1.0);
}

#version 450
// The mini-engine's one scene pass: world-space vertices (the loader flattened the node
// hierarchy), so the only transform is the camera's.
#extension GL_GOOGLE_include_directive : require
#include "SceneDraw.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 0) out vec3 outWorldPosition;
layout(location = 1) out vec3 outWorldNormal;

void main() {
    outWorldPosition = inPosition;
    outWorldNormal = inNormal;
    gl_Position = draw.viewProjection * vec4(inPosition, 1.0);
}

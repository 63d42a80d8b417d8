// Push constants of a scene draw (SceneRenderer.cpp's DrawConstants has the same layout).
layout(push_constant) uniform DrawConstants {
    mat4 viewProjection;
    vec4 baseColor;
    vec4 cameraPosition;  // xyz: the eye in world space (orthographic: a point far behind it)
} draw;

#version 450 core
// The GL twin of Scene.frag: world normals for HBAO+ (raw, decode scale 1 and bias 0) and a
// simply lit colour, a warm key light and a cool sky fill. The normal is turned towards the
// camera using the geometric normal's side (the test does not depend on that normal's sign, so
// neither on dFdy's: it is the same as Scene.frag's here anyway, since GLSceneRenderer draws into
// framebuffer objects with glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE), where window y grows
// with the memory row as Vulkan's framebuffer y does).
layout(location = 1) uniform vec4 baseColor;
layout(location = 2) uniform vec4 cameraPosition;  // xyz: the eye (orthographic: far behind it)

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inWorldNormal;
layout(location = 0) out vec4 outNormal;
layout(location = 1) out vec4 outColour;

void main() {
    vec3 n = normalize(inWorldNormal);
    const vec3 geometric = cross(dFdx(inWorldPosition), dFdy(inWorldPosition));
    const vec3 toCamera = cameraPosition.xyz - inWorldPosition;
    if (dot(geometric, toCamera) * dot(geometric, n) < 0.0) n = -n;
    outNormal = vec4(n, 0.0);
    const vec3 keyDirection = normalize(vec3(-0.4, 0.8, -0.5));
    const float key = max(dot(n, keyDirection), 0.0);
    const float sky = 0.5 + 0.5 * n.y;
    const vec3 light = vec3(1.0, 0.95, 0.85) * (0.7 * key) + vec3(0.55, 0.65, 0.8) * (0.45 * sky);
    outColour = vec4(baseColor.rgb * light, 1.0);
}

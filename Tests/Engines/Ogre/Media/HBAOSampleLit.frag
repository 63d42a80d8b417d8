#version 330 core
uniform vec4 baseColour;
in vec3 worldNormal;
out vec4 fragColour;

void main() {
    vec3 n = normalize(worldNormal);
    float sun = max(dot(n, normalize(vec3(0.4, 0.8, -0.45))), 0.0);
    float sky = 0.5 + 0.5 * n.y;
    fragColour = vec4(baseColour.rgb * (0.25 + 0.45 * sky + 0.55 * sun), 1.0);
}

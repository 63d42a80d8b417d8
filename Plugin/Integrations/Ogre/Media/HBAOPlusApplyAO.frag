#version 330 core
uniform sampler2D sceneColour;
uniform sampler2D ambientOcclusion;
in vec2 uv;
out vec4 fragColour;

void main() {
    vec4 colour = texture(sceneColour, uv);
    fragColour = vec4(colour.rgb * texture(ambientOcclusion, uv).rgb, colour.a);
}

// Composite: one triangle covering the viewport (scissored to it).
#version 450
#ifdef HBAO_GL
#define gl_VertexIndex gl_VertexID
#endif
void main() {
    vec2 p = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}

#version 450 core
// Test fragment shader: a texture scaled by a tint and a gain.
in vec2 v_uv;
uniform sampler2D tex;
uniform vec4 u_tint;
uniform float u_gain;
out vec4 frag_color;

void main() {
    frag_color = texture(tex, v_uv) * u_tint * u_gain;
}

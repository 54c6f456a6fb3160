#version 450 core
// Test vertex shader: object-space position through u_mvp, texture coordinates passed on.
in vec3 a_position;
in vec2 a_texcoord;
uniform mat4 u_mvp;
out vec2 v_uv;

void main() {
    v_uv = a_texcoord;
    gl_Position = u_mvp * vec4(a_position, 1.0);
}

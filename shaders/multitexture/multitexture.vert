#version 450 core
// Multitexturing (seed §2.2), GLSL 4.50: two texture units, each with its own coordinates
// (the thesis's gl_TextureMatrix[0] and [1] become scale-and-offset uniforms; the host
// reduces the offsets modulo 1 in double).
in vec3 a_position;
in vec2 a_texcoord0;
in vec2 a_texcoord1;

uniform mat4 u_model_view_projection;
uniform vec2 u_texcoord_scale0, u_texcoord_offset0;
uniform vec2 u_texcoord_scale1, u_texcoord_offset1;

out vec2 v_texcoord0;
out vec2 v_texcoord1;

void main() {
    v_texcoord0 = a_texcoord0 * u_texcoord_scale0 + u_texcoord_offset0;
    v_texcoord1 = a_texcoord1 * u_texcoord_scale1 + u_texcoord_offset1;
    gl_Position = u_model_view_projection * vec4(a_position, 1.0);
}

#version 450 core
// Multitexturing (seed §2.2), GLSL 4.50: two texture units, each with its own coordinates
// (the thesis's gl_TextureMatrix[0] and [1] become scale-and-offset uniforms).
in vec3 a_position;
in vec2 a_texcoord0;
in vec2 a_texcoord1;

uniform mat4 u_model_view_projection;
uniform vec4 u_texcoord_transform0;  // xy scale, zw offset
uniform vec4 u_texcoord_transform1;

out vec2 v_texcoord0;
out vec2 v_texcoord1;

void main() {
    v_texcoord0 = a_texcoord0 * u_texcoord_transform0.xy + u_texcoord_transform0.zw;
    v_texcoord1 = a_texcoord1 * u_texcoord_transform1.xy + u_texcoord_transform1.zw;
    gl_Position = u_model_view_projection * vec4(a_position, 1.0);
}

#version 450 core
// Basic texturing (seed §2.1), GLSL 4.50: the thesis's gl_TextureMatrix[0] · gl_MultiTexCoord0
// becomes an explicit scale and offset (the host reduces the offset modulo 1, so a large one
// keeps its fraction), and ftransform() an explicit model-view-projection.
in vec3 a_position;
in vec2 a_texcoord;

uniform mat4 u_model_view_projection;
uniform vec2 u_texcoord_scale;
uniform vec2 u_texcoord_offset;

out vec2 v_texcoord;

void main() {
    v_texcoord = a_texcoord * u_texcoord_scale + u_texcoord_offset;
    gl_Position = u_model_view_projection * vec4(a_position, 1.0);
}

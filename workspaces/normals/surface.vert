#version 450 core
// World-space position and normal for the passes and geometry shaders of this workspace.
in vec3 a_position;
in vec3 a_normal;
in vec2 a_texcoord;

uniform mat4 u_model_view_projection;
uniform mat4 u_model;
uniform mat3 u_model_normal_matrix;

out vec3 v_world;
out vec3 v_normal;
out vec2 v_texcoord;

void main() {
    gl_Position = u_model_view_projection * vec4(a_position, 1.0);
    v_world = (u_model * vec4(a_position, 1.0)).xyz;
    v_normal = normalize(u_model_normal_matrix * a_normal);
    v_texcoord = a_texcoord;
}

#version 450 core
// Equirectangular environment lookup: world-space position and normal to the fragment stage,
// where the reflection is computed per fragment.
in vec3 a_position;
in vec3 a_normal;
in vec2 a_texcoord;

uniform mat4 u_model_view_projection;
uniform mat4 u_model;
uniform mat3 u_model_normal_matrix;

out vec2 v_texcoord;
out vec3 v_world_position;
out vec3 v_world_normal;

void main() {
    gl_Position = u_model_view_projection * vec4(a_position, 1.0);
    v_world_position = vec3(u_model * vec4(a_position, 1.0));
    v_world_normal = u_model_normal_matrix * a_normal;
    v_texcoord = a_texcoord;
}

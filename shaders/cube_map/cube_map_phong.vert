#version 450 core
// Cube mapping with Phong lighting: the thesis's per-vertex world-space reflection, plus
// world-space position and normal for per-fragment lighting.
#include "tamarin/normalize.glsl"
in vec3 a_position;
in vec3 a_normal;
in vec2 a_texcoord;

uniform mat4 u_model_view_projection;
uniform mat4 u_model;
uniform mat3 u_model_normal_matrix;
uniform vec3 u_camera_position;

out vec2 v_texcoord;
out vec3 v_reflection;
out vec3 v_world_position;
out vec3 v_world_normal;

void main() {
    gl_Position = u_model_view_projection * vec4(a_position, 1.0);
    v_world_position = vec3(u_model * vec4(a_position, 1.0));
    v_world_normal = u_model_normal_matrix * a_normal;
    vec3 eye = normalize(v_world_position - u_camera_position);
    v_reflection = reflect(eye, tam_safe_normalize(v_world_normal, vec3(0.0, 1.0, 0.0)));
    v_texcoord = a_texcoord;
}

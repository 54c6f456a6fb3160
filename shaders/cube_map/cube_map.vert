#version 450 core
// Cube mapping (seed §2.4), GLSL 4.50: the world-space reflection of the view vector, per
// vertex as in the thesis (ModelWorld4x4 → u_model, mViewPosition → u_camera_position). The
// normal goes through the model's inverse-transpose, which the thesis's upper 3×3 equals for
// rotations and uniform scale.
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

void main() {
    gl_Position = u_model_view_projection * vec4(a_position, 1.0);
    vec4 world_position = u_model * vec4(a_position, 1.0);
    vec3 N = tam_safe_normalize(u_model_normal_matrix * a_normal, vec3(0.0, 1.0, 0.0));
    vec3 eye = normalize(world_position.xyz - u_camera_position);
    v_reflection = reflect(eye, N);
    v_texcoord = a_texcoord;
}

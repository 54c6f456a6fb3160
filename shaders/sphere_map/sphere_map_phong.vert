#version 450 core
// Sphere mapping with Phong lighting (seed §2.3): the thesis's per-vertex sphere-map
// coordinates, plus eye-space position and normal for per-fragment lighting.
#include "tamarin/sphere_map.glsl"
#include "tamarin/normalize.glsl"

in vec3 a_position;
in vec3 a_normal;
in vec2 a_texcoord;

uniform mat4 u_model_view_projection;
uniform mat4 u_model_view;
uniform mat3 u_normal_matrix;

out vec2 v_texcoord;
out vec2 v_sphere_coords;
out vec3 v_eye_position;
out vec3 v_eye_normal;

void main() {
    gl_Position = u_model_view_projection * vec4(a_position, 1.0);
    v_texcoord = a_texcoord;
    v_eye_position = vec3(u_model_view * vec4(a_position, 1.0));
    v_eye_normal = u_normal_matrix * a_normal;
    vec3 R = reflect(normalize(v_eye_position), tam_safe_normalize(v_eye_normal, vec3(0.0, 0.0, 1.0)));
    v_sphere_coords = tam_sphere_map_coords(R);
}

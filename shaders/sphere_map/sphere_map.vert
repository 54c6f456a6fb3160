#version 450 core
// Sphere mapping (seed §2.3), GLSL 4.50, per vertex as in the thesis: the eye-space reflection
// of the view vector picks the sphere-map texel; the coordinates are interpolated.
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

void main() {
    gl_Position = u_model_view_projection * vec4(a_position, 1.0);
    v_texcoord = a_texcoord;
    vec3 U = normalize(vec3(u_model_view * vec4(a_position, 1.0)));
    vec3 N = tam_safe_normalize(u_normal_matrix * a_normal, vec3(0.0, 0.0, 1.0));
    vec3 R = reflect(U, N);
    v_sphere_coords = tam_sphere_map_coords(R);
}

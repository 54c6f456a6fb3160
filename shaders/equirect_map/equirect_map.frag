#version 450 core
// Equirectangular environment lookup, combined as cube mapping does: (base + env) / 2.
#include "tamarin/equirect.glsl"
#include "tamarin/normalize.glsl"

in vec2 v_texcoord;
in vec3 v_world_position;
in vec3 v_world_normal;

uniform sampler2D baseMap;
uniform sampler2D envMap;
uniform vec3 u_camera_position;

out vec4 frag_color;

void main() {
    vec3 eye = normalize(v_world_position - u_camera_position);
    vec3 R = reflect(eye, tam_safe_normalize(v_world_normal, vec3(0.0, 1.0, 0.0)));
    vec3 base = texture(baseMap, v_texcoord).rgb;
    vec3 env = tam_equirect_sample(envMap, R).rgb;
    frag_color = vec4((base + env) / 2.0, 1.0);
}

#version 450 core
// Cube mapping with Phong lighting, in world space:
//     colour = (base · (Ia·ka + Id·kd·(L·N)) + cube) / 2 + Is·ks·(R·V)^n
#include "tamarin/phong.glsl"
#include "tamarin/normalize.glsl"

in vec2 v_texcoord;
in vec3 v_reflection;
in vec3 v_world_position;
in vec3 v_world_normal;

uniform sampler2D baseMap;
uniform samplerCube cubeMap;
uniform vec3 u_camera_position;
uniform vec3 u_light_position;
uniform vec3 u_light_ambient, u_light_diffuse, u_light_specular;
uniform vec3 u_material_ambient, u_material_diffuse, u_material_specular;
uniform float u_material_shininess;

out vec4 frag_color;

void main() {
    vec3 N = tam_safe_normalize(v_world_normal, vec3(0.0, 1.0, 0.0));
    vec3 L = normalize(u_light_position - v_world_position);
    vec3 V = normalize(u_camera_position - v_world_position);
    TamPhongTerms phong = tam_phong(N, L, V, u_light_ambient, u_light_diffuse, u_light_specular,
                                    u_material_ambient, u_material_diffuse, u_material_specular,
                                    u_material_shininess);
    vec3 base = texture(baseMap, v_texcoord).rgb;
    vec3 cube = texture(cubeMap, v_reflection).rgb;
    frag_color = vec4((base * phong.ambient_diffuse + cube) / 2.0 + phong.specular, 1.0);
}

#version 450 core
// Sphere mapping with Phong lighting (seed §2.3), in eye space:
//     colour = base · (Ia·ka + Id·kd·(L·N)) + Is·ks·(R·V)^n + env · reflection
#include "tamarin/phong.glsl"
#include "tamarin/normalize.glsl"

in vec2 v_texcoord;
in vec2 v_sphere_coords;
in vec3 v_eye_position;
in vec3 v_eye_normal;

uniform sampler2D colorMap;
uniform sampler2D envMap;
uniform float u_reflection;
uniform mat4 u_view;
uniform vec3 u_light_position;  // world
uniform vec3 u_light_ambient, u_light_diffuse, u_light_specular;
uniform vec3 u_material_ambient, u_material_diffuse, u_material_specular;
uniform float u_material_shininess;

out vec4 frag_color;

void main() {
    vec3 N = tam_safe_normalize(v_eye_normal, vec3(0.0, 0.0, 1.0));
    vec3 light_eye = vec3(u_view * vec4(u_light_position, 1.0));
    vec3 L = normalize(light_eye - v_eye_position);
    vec3 V = normalize(-v_eye_position);
    TamPhongTerms phong = tam_phong(N, L, V, u_light_ambient, u_light_diffuse, u_light_specular,
                                    u_material_ambient, u_material_diffuse, u_material_specular,
                                    u_material_shininess);
    vec4 base = texture(colorMap, v_texcoord);
    vec4 env = texture(envMap, v_sphere_coords);
    frag_color = vec4(base.rgb * phong.ambient_diffuse + phong.specular + env.rgb * u_reflection, 1.0);
}

#version 450 core
in vec3 v_world;
in vec3 v_normal;
in float v_height;

uniform vec3 u_light_position;

out vec4 frag_color;

void main() {
    float diffuse = max(dot(normalize(v_normal), normalize(u_light_position - v_world)), 0.0);
    vec3 low = vec3(0.2, 0.45, 0.2), high = vec3(0.85, 0.85, 0.8);
    vec3 albedo = mix(low, high, smoothstep(-0.2, 0.8, v_height));
    frag_color = vec4(albedo * (0.25 + 0.75 * diffuse), 1.0);
}

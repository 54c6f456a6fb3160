#version 450 core
in vec3 v_world;
in vec3 v_normal;
in vec2 v_texcoord;

uniform vec3 u_light_position;

out vec4 frag_color;

void main() {
    float diffuse = max(dot(normalize(v_normal), normalize(u_light_position - v_world)), 0.0);
    frag_color = vec4(vec3(0.25, 0.35, 0.6) * (0.2 + 0.8 * diffuse), 1.0);
}

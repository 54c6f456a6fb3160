#version 450 core
// A checker-textured, diffusely lit surface: the scene that the next pass reads back.
in vec3 v_world;
in vec3 v_normal;
in vec2 v_texcoord;

uniform sampler2D tex;
uniform vec3 u_light_position;

out vec4 frag_color;

void main() {
    vec3 n = normalize(v_normal);
    float diffuse = max(dot(n, normalize(u_light_position - v_world)), 0.0);
    frag_color = vec4(texture(tex, v_texcoord * vec2(2.0, 1.0)).rgb * (0.25 + 0.75 * diffuse), 1.0);
}

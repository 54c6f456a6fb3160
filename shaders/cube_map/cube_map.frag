#version 450 core
// Cube mapping (seed §2.4), GLSL 4.50: the average of the base texture and the environment.
in vec2 v_texcoord;
in vec3 v_reflection;

uniform sampler2D baseMap;
uniform samplerCube cubeMap;

out vec4 frag_color;

void main() {
    vec4 base_color = texture(baseMap, v_texcoord);
    vec3 cube_color = texture(cubeMap, v_reflection).rgb;
    frag_color = vec4((base_color.rgb + cube_color) / 2.0, 1.0);
}

#version 450 core
// Sphere mapping (seed §2.3), GLSL 4.50: base colour plus the reflected environment.
in vec2 v_texcoord;
in vec2 v_sphere_coords;

uniform sampler2D colorMap;
uniform sampler2D envMap;
uniform float u_reflection;  // the thesis's `const float reflection = 0.4`

out vec4 frag_color;

void main() {
    vec4 color = texture(colorMap, v_texcoord);
    vec4 env = texture(envMap, v_sphere_coords);
    frag_color = color + env * u_reflection;
}

#version 450 core
// A fullscreen triangle at the far plane; the fragment stage turns each pixel into a direction.
in vec3 a_position;  // clip space

out vec2 v_ndc;

void main() {
    v_ndc = a_position.xy;
    gl_Position = vec4(a_position.xy, 1.0, 1.0);
}

#version 450 core
// A fullscreen triangle at the far plane (whose depth the host says: it reverses depth by
// default); the fragment stage turns each pixel into a direction.
in vec3 a_position;  // clip space

uniform float u_far_depth;

out vec2 v_ndc;

void main() {
    v_ndc = a_position.xy;
    gl_Position = vec4(a_position.xy, u_far_depth, 1.0);
}

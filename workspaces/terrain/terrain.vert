#version 450 core
// Patch corners in world space, in gl_Position: the tessellation stages project them.
in vec3 a_position;
uniform mat4 u_model;
void main() { gl_Position = u_model * vec4(a_position, 1.0); }

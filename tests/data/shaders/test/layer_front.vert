#version 450 core
// Test: the same mesh as layer.vert, lifted by u_front_lift instead.
in vec3 a_position;
uniform mat4 u_model;
uniform mat4 u_view_projection;
uniform float u_front_lift;

void main() {
    vec4 world = u_model * vec4(a_position, 1.0);
    world.y += u_front_lift;
    gl_Position = u_view_projection * world;
}

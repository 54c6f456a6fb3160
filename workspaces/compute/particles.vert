#version 450
// Vertex pulling: vertex i is particle i of the buffer the compute pass integrates.
struct Particle {
    vec4 position;
    vec4 velocity;
};
layout(std430) readonly buffer Particles { Particle particles[]; };
uniform mat4 u_model_view_projection;
out float v_speed;
void main() {
    Particle particle = particles[gl_VertexID];
    v_speed = length(particle.velocity.xyz);
    gl_Position = u_model_view_projection * vec4(particle.position.xyz, 1.0);
}

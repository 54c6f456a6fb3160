#version 450
// One semi-implicit Euler step of a damped spring towards the origin:
// v += (-k p - c v) dt, then p += v dt (the CPU side: tests/render/compute_gl_test.cpp).
layout(local_size_x = 64) in;
struct Particle {
    vec4 position;
    vec4 velocity;
};
layout(std430) buffer Particles { Particle particles[]; };
uniform float u_dt;
uniform float u_stiffness;
uniform float u_damping;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= uint(particles.length())) return;
    vec3 p = particles[i].position.xyz;
    vec3 v = particles[i].velocity.xyz;
    v += (-u_stiffness * p - u_damping * v) * u_dt;
    p += v * u_dt;
    particles[i].position.xyz = p;
    particles[i].velocity.xyz = v;
}

#version 450
// One generation of Conway's Game of Life (B3/S23) on a torus.
layout(local_size_x = 8, local_size_y = 8) in;
layout(r32ui) uniform readonly uimage2D u_now;
layout(r32ui) uniform writeonly uimage2D u_next;

void main() {
    ivec2 size = imageSize(u_now);
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= size.x || p.y >= size.y) return;
    uint neighbours = 0u;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
            if (dx != 0 || dy != 0) neighbours += imageLoad(u_now, (p + ivec2(dx, dy) + size) % size).r;
    uint alive = imageLoad(u_now, p).r;
    uint next = neighbours == 3u || (alive == 1u && neighbours == 2u) ? 1u : 0u;
    imageStore(u_next, p, uvec4(next));
}

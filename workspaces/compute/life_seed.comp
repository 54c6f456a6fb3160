#version 450
// Generation 0: each cell alive with probability 1/3, from a hash of its index alone, so the
// CPU side of a test makes the same board (tests/render/compute_gl_test.cpp).
layout(local_size_x = 8, local_size_y = 8) in;
layout(r32ui) uniform writeonly uimage2D u_cells;

uint lowbias32(uint x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

void main() {
    ivec2 size = imageSize(u_cells);
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= size.x || p.y >= size.y) return;
    uint alive = lowbias32(uint(p.y * size.x + p.x)) < 0x55555555u ? 1u : 0u;
    imageStore(u_cells, p, uvec4(alive));
}

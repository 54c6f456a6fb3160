#version 450
// The 1024 block totals scanned: block_sums[b] is then the sum of blocks 0..b.
layout(local_size_x = 1024) in;
layout(std430) buffer BlockSums { uint block_sums[]; };
uint scan_in_group(uint value);

void main() {
    uint i = gl_LocalInvocationID.x;
    block_sums[i] = scan_in_group(block_sums[i]);
}

#version 450
// Each block of 1024 values scanned in place; the block's total goes to BlockSums.
layout(local_size_x = 1024) in;
layout(std430) buffer Values { uint values[]; };
layout(std430) buffer BlockSums { uint block_sums[]; };
uint scan_in_group(uint value);

void main() {
    uint i = gl_GlobalInvocationID.x;
    uint sum = scan_in_group(values[i]);
    values[i] = sum;
    if (gl_LocalInvocationID.x == 1023u) block_sums[gl_WorkGroupID.x] = sum;
}

#version 450
// Every block after the first gets the total of the blocks before it.
layout(local_size_x = 1024) in;
layout(std430) buffer Values { uint values[]; };
layout(std430) buffer BlockSums { uint block_sums[]; };

void main() {
    uint b = gl_WorkGroupID.x;
    if (b > 0u) values[gl_GlobalInvocationID.x] += block_sums[b - 1u];
}

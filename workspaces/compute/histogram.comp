#version 450
// 16 bins by the top four bits of each sample, counted with atomicAdd; the samples at or above
// 2^31 also by an atomic counter.
layout(local_size_x = 256) in;
layout(std430) readonly buffer Samples { uint samples[]; };
layout(std430) buffer Bins { uint bins[]; };
layout(binding = 0, offset = 0) uniform atomic_uint u_high;

void main() {
    uint s = samples[gl_GlobalInvocationID.x];
    atomicAdd(bins[s >> 28], 1u);
    if (s >= 0x80000000u) atomicCounterIncrement(u_high);
}

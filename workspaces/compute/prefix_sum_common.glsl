#version 450
// The inclusive scan of 1024 uints in shared memory (Hillis and Steele), shared by the block
// pass and the pass that scans the block sums: one invocation per element.
layout(local_size_x = 1024) in;
shared uint s_scan[1024];

uint scan_in_group(uint value) {
    uint i = gl_LocalInvocationID.x;
    s_scan[i] = value;
    barrier();
    for (uint offset = 1u; offset < 1024u; offset <<= 1) {
        uint add = i >= offset ? s_scan[i - offset] : 0u;
        barrier();
        s_scan[i] += add;
        barrier();
    }
    return s_scan[i];
}

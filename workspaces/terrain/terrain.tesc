#version 450 core
// Each edge's level from its midpoint's distance to the camera: both triangles sharing an
// edge compute the same level, so the surface has no cracks.
layout(vertices = 3) out;

uniform vec3 u_camera_position;
uniform float u_max_level;

float level(int a, int b) {
    float d = distance(0.5 * (gl_in[a].gl_Position.xyz + gl_in[b].gl_Position.xyz), u_camera_position);
    return clamp(u_max_level * 2.0 / d, 1.0, u_max_level);
}

void main() {
    gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    if (gl_InvocationID == 0) {
        gl_TessLevelOuter[0] = level(1, 2);
        gl_TessLevelOuter[1] = level(2, 0);
        gl_TessLevelOuter[2] = level(0, 1);
        gl_TessLevelInner[0] = max(gl_TessLevelOuter[0], max(gl_TessLevelOuter[1], gl_TessLevelOuter[2]));
    }
}

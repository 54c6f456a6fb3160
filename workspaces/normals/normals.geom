#version 450 core
// One segment per vertex of each triangle, from the vertex along its normal.
layout(triangles) in;
layout(line_strip, max_vertices = 6) out;

in vec3 v_world[];
in vec3 v_normal[];

uniform mat4 u_view_projection;
uniform float u_length;

void main() {
    for (int i = 0; i < 3; ++i) {
        gl_Position = u_view_projection * vec4(v_world[i], 1.0);
        EmitVertex();
        gl_Position = u_view_projection * vec4(v_world[i] + u_length * normalize(v_normal[i]), 1.0);
        EmitVertex();
        EndPrimitive();
    }
}

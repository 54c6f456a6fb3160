#version 450 core
// Fur as shells: each invocation emits the triangle pushed out along its normals to one
// shell's height; the fragment shader thins the strands with height.
layout(triangles, invocations = 8) in;
layout(triangle_strip, max_vertices = 3) out;

float shell_height(int k);

in vec3 v_world[];
in vec3 v_normal[];
in vec2 v_texcoord[];

uniform mat4 u_view_projection;
uniform float u_length;

out vec3 g_normal;
out vec2 g_texcoord;
out float g_height;

void main() {
    const float h = shell_height(gl_InvocationID);
    for (int i = 0; i < 3; ++i) {
        gl_Position = u_view_projection * vec4(v_world[i] + u_length * h * v_normal[i], 1.0);
        g_normal = v_normal[i];
        g_texcoord = v_texcoord[i];
        g_height = h;
        EmitVertex();
    }
    EndPrimitive();
}

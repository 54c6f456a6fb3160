#version 450 core
// The height field h(x, z) = u_height · sin(3x) · cos(2z) + ½ u_height · sin(5x + 4z), and
// its normal from the analytic derivatives.
layout(triangles, equal_spacing, ccw) in;

uniform mat4 u_view_projection;
uniform float u_height;

out vec3 v_world;
out vec3 v_normal;
out float v_height;

void main() {
    vec3 p = gl_TessCoord.x * gl_in[0].gl_Position.xyz + gl_TessCoord.y * gl_in[1].gl_Position.xyz +
             gl_TessCoord.z * gl_in[2].gl_Position.xyz;
    float h = u_height * (sin(3.0 * p.x) * cos(2.0 * p.z) + 0.5 * sin(5.0 * p.x + 4.0 * p.z));
    float dx = u_height * (3.0 * cos(3.0 * p.x) * cos(2.0 * p.z) + 2.5 * cos(5.0 * p.x + 4.0 * p.z));
    float dz = u_height * (-2.0 * sin(3.0 * p.x) * sin(2.0 * p.z) + 2.0 * cos(5.0 * p.x + 4.0 * p.z));
    v_world = vec3(p.x, h, p.z);
    v_normal = normalize(vec3(-dx, 1.0, -dz));
    v_height = h / (1.5 * u_height);
    gl_Position = u_view_projection * vec4(v_world, 1.0);
}

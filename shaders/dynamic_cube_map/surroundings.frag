#version 450 core
// The surroundings: the procedural environment with a sun that circles the sky over time,
// seen through the current camera (each cube face, or the frame's camera for the backdrop).
#include "tamarin/environment.glsl"

in vec2 v_ndc;

uniform mat4 u_inverse_view_projection;
uniform vec3 u_camera_position;
uniform float u_time;  // seconds, modulo one turn of the sun (4π s), reduced by the host

out vec4 frag_color;

void main() {
    // Any depth inside the frustum will do: the direction from the eye is what matters.
    vec4 far_point = u_inverse_view_projection * vec4(v_ndc, 0.5, 1.0);
    vec3 direction = far_point.xyz / far_point.w - u_camera_position;
    float a = u_time * 0.5;  // radians: the sun turns at 0.5 rad/s about the vertical axis
    vec3 sun = vec3(0.4 * cos(a) + 0.75 * sin(a), 0.5, 0.4 * sin(a) - 0.75 * cos(a));
    frag_color = vec4(tam_environment(direction, sun, 0.05, 20.0), 1.0);
}

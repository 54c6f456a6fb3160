#version 450 core
// Reflection on the front faces, laid over the refraction by alpha blending with a constant
// reflectivity: one frame, two passes.
in vec3 v_world;
in vec3 v_normal;

uniform samplerCube env;
uniform vec3 u_camera_position;
uniform float u_reflectivity;

out vec4 frag_color;

void main() {
    vec3 incident = normalize(v_world - u_camera_position);
    vec3 mirrored = reflect(incident, normalize(v_normal));
    frag_color = vec4(texture(env, mirrored).rgb, u_reflectivity);
}

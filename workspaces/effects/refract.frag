#version 450 core
// Refraction, drawn on the back faces (the pass culls front faces): the far side of the
// glass, seen through it, bent by the ratio of refractive indices.
in vec3 v_world;
in vec3 v_normal;

uniform samplerCube env;
uniform vec3 u_camera_position;
uniform float u_eta;

out vec4 frag_color;

void main() {
    vec3 incident = normalize(v_world - u_camera_position);
    vec3 n = normalize(v_normal);
    vec3 bent = refract(incident, faceforward(n, incident, n), u_eta);
    frag_color = vec4(texture(env, bent).rgb * vec3(0.80, 0.95, 1.00), 1.0);
}

#version 450 core
// Sphere mapping, per fragment: the reflection is computed for every pixel, so the rim of the
// sphere map is reached where the surface really turns away instead of being interpolated
// across a triangle. The texel is fetched with explicit gradients, the map's Jacobian applied
// to the derivatives of R: at the silhouette the coordinates of a quad's helper lanes jump
// across the whole map, and their own derivatives would select the 1×1 mip level, a grey ring
// (tests/render/sphere_map_rim_test.cpp measures it).
#include "tamarin/sphere_map.glsl"
#include "tamarin/normalize.glsl"

in vec2 v_texcoord;
in vec3 v_eye_position;
in vec3 v_eye_normal;

uniform sampler2D colorMap;
uniform sampler2D envMap;
uniform float u_reflection;

out vec4 frag_color;

void main() {
    vec3 U = normalize(v_eye_position);
    vec3 N = tam_safe_normalize(v_eye_normal, vec3(0.0, 0.0, 1.0));
    vec3 R = reflect(U, N);
    vec2 coords = tam_sphere_map_coords(R);
    vec2 gx = tam_sphere_map_coords_differential(R, dFdx(R));
    vec2 gy = tam_sphere_map_coords_differential(R, dFdy(R));
    vec4 color = texture(colorMap, v_texcoord);
    vec4 env = textureGrad(envMap, coords, gx, gy);
    frag_color = color + env * u_reflection;
}

#version 450 core
// Sphere mapping, per fragment: the reflection is computed for every pixel, so the rim of the
// sphere map is reached where the surface really turns away instead of being interpolated
// across a triangle. The texel is fetched with the gradients of the smooth (per-vertex-like)
// coordinates' neighbourhood: at the silhouette the per-pixel coordinates jump across the
// whole map and their derivatives would select the smallest mip level, a grey seam.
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
    // Gradients of the direction on the sphere map's disc, not of the wrapped coordinates.
    vec2 gx = dFdx(coords), gy = dFdy(coords);
    float limit = 0.05;  // a footprint of at most 5% of the map: never the 1×1 level
    gx = length(gx) > limit ? gx * (limit / length(gx)) : gx;
    gy = length(gy) > limit ? gy * (limit / length(gy)) : gy;
    vec4 color = texture(colorMap, v_texcoord);
    vec4 env = textureGrad(envMap, coords, gx, gy);
    frag_color = color + env * u_reflection;
}

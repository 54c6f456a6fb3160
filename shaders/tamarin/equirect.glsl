// Equirectangular (latitude-longitude) lookup, in the host's convention (host/image/cube_map.h):
// u = ½ + atan2(x, −z)/2π, so −Z is the middle of the image, and v = acos(y)/π from the top
// row; the host uploads images top row at t = 1, so t = 1 − v.
//
// Two hazards: atan(0, 0) straight up or down is undefined in GLSL (the host's convention
// gives u = ½ there), and u jumps from 1 to 0 at the back seam, so its screen derivatives there
// are huge and would select the smallest mip level. The second is met by also computing u
// shifted by half a turn and using whichever has the smaller derivative for the gradients
// (Tarini's trick), so the seam is sampled like any other place.
vec2 tam_equirect_coords(vec3 d) {
    d = normalize(d);
    float u = (d.x == 0.0 && d.z == 0.0) ? 0.5 : 0.5 + atan(d.x, -d.z) / 6.28318530717958648;
    float v = acos(clamp(d.y, -1.0, 1.0)) / 3.14159265358979324;
    return vec2(u, 1.0 - v);
}

vec4 tam_equirect_sample(sampler2D map, vec3 direction) {
    vec2 st = tam_equirect_coords(direction);
    float u_shifted = fract(st.x + 0.5) - 0.5;
    vec2 dx = vec2(dFdx(st.x), dFdx(st.y));
    vec2 dy = vec2(dFdy(st.x), dFdy(st.y));
    float dxs = dFdx(u_shifted), dys = dFdy(u_shifted);
    if (abs(dxs) < abs(dx.x)) dx.x = dxs;
    if (abs(dys) < abs(dy.x)) dy.x = dys;
    return textureGrad(map, st, dx, dy);
}

// Sphere-map coordinates from an eye-space reflection vector R (seed §2.3).
//
// The thesis computes m = 2·sqrt(Rx² + Ry² + (Rz + 1)²), s = Rx/m + ½, t = Ry/m + ½. As R
// turns away from the viewer towards (0, 0, −1) both numerator and m go to zero: 0/0 at the
// silhouette, NaN for R exactly (0, 0, −1). (Rx, Ry, Rz + 1) is the sphere map's normal up to
// length, so normalising it is the same formula; where it has no length left, the limit lies on
// the rim in the direction of (Rx, Ry), and with no direction at all any rim point will do.
vec2 tam_sphere_map_coords(vec3 R) {
    vec3 h = vec3(R.xy, R.z + 1.0);
    float len = length(h);
    vec2 n;
    if (len > 1e-7) n = h.xy / len;
    else n = dot(R.xy, R.xy) > 0.0 ? normalize(R.xy) : vec2(1.0, 0.0);
    return n * 0.5 + 0.5;
}

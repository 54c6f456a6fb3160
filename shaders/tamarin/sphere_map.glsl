// Sphere-map coordinates from an eye-space reflection vector R (seed §2.3).
//
// The thesis computes m = 2·sqrt(Rx² + Ry² + (Rz + 1)²), s = Rx/m + ½, t = Ry/m + ½: the
// sphere map's normal is (Rx, Ry, Rz + 1) normalised. As R turns towards (0, 0, −1), Rz + 1
// cancels: 0/0 (NaN) at R = (0, 0, −1) exactly, and next to it the few-ulp length error that
// reflect() of normalised vectors always has lands entirely in Rz + 1, which moves the
// coordinates off the rim towards the centre (a lookup tens of degrees from R).
//
// Here the normal's distance from the centre is computed without cancellation, from the
// direction of R (R need not be unit length): with r = R/|R|,
//     |n.xy| = sqrt((1 − rz) / 2)              behind the viewer's plane (rz < 0), towards (Rx, Ry),
//     n.xy  = r.xy / sqrt(2 (1 + rz))          in front (rz ≥ 0), where 1 + rz ≥ 1;
// the same function, continuous at rz = 0. R is first scaled by its largest component so no
// dot product under- or overflows. Where (Rx, Ry) is exactly 0 (or subnormal, which GLSL may
// flush) and R points away, every rim point is a limit and (1, ½) is returned; R = 0 gives the
// centre. The coordinates are always in [0, 1] and never NaN for finite R.
vec2 tam_sphere_map_coords(vec3 R) {
    float m = max(abs(R.x), max(abs(R.y), abs(R.z)));
    if (!(m > 0.0)) return vec2(0.5);
    vec3 r = R / m;
    float len = length(r);  // in [1, √3]
    vec2 n;
    if (r.z >= 0.0) {
        n = r.xy / sqrt(2.0 * len * (len + r.z));
    } else {
        float k = max(abs(r.x), abs(r.y));
        vec2 towards = k > 0.0 ? normalize(r.xy / k) : vec2(1.0, 0.0);
        n = towards * sqrt((len - r.z) / (2.0 * len));
    }
    return clamp(n * 0.5 + 0.5, 0.0, 1.0);  // rounding may not leave [0, 1] either
}

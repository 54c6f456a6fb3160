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

// The change of tam_sphere_map_coords(R) for a small change dR of R: the map's Jacobian at R
// applied to dR, for textureGrad. dFdx of the coordinates themselves is a difference across a
// 2×2 quad; where the quad's helper lanes lie past the silhouette (normals extrapolated) their
// reflection passes (0, 0, −1) and their coordinates land across the rim, a jump of up to the
// whole map that selects the 1×1 mip level: a grey ring at the silhouette. R itself stays
// smooth across the quad, so J·dFdx(R) is the footprint of the pixel's own neighbourhood.
// With r = R/|R| and n = (r + ẑ)/|r + ẑ| the map's normal:
//     dr = (I − r rᵀ) dR / |R|,   dn = (I − n nᵀ) dr / |r + ẑ|,   d(s, t) = dn.xy / 2,
// where |r + ẑ|² = 2(1 + rz) is computed as 2|rxy|² / (1 − rz) behind the viewer, without
// cancellation. The footprint grows as 1/|r + ẑ| towards the rim, as the map's texels do in
// direction space; a footprint larger than the map is the whole map (clamped to ±1).
vec2 tam_sphere_map_coords_differential(vec3 R, vec3 dR) {
    float m = max(abs(R.x), max(abs(R.y), abs(R.z)));
    if (!(m > 0.0)) return vec2(0.0);
    vec3 r = R / m;
    vec3 d = dR / m;
    float len = length(r);  // in [1, √3]
    r /= len;
    d /= len;
    vec3 dr = d - r * dot(r, d);
    float one_plus_rz = r.z >= 0.0 ? 1.0 + r.z : dot(r.xy, r.xy) / (1.0 - r.z);
    float h = sqrt(2.0 * one_plus_rz);
    if (!(h > 0.0)) return vec2(1.0);  // exactly backwards: every rim point is this direction
    vec3 n = vec3(r.xy, one_plus_rz) / h;
    return clamp(0.5 * (dr - n * dot(n, dr)).xy / h, -1.0, 1.0);
}

// Blinn's half vector H = normalize(L + V), with L towards the light and V towards the viewer,
// both unit length, and the surface normal N. It is stable where the textbook form is not:
//
// - L + V is normalized after scaling by its largest component, so the tiny sum L ≈ −V leaves
//   (a few ulp, or 1e-30) still has its direction: dot() cannot underflow to 0/0. A sum the
//   device flushes to 0 (subnormal) counts as L = −V.
// - L = −V exactly has no half vector: every unit vector perpendicular to L bisects the pair,
//   and normalize(L + V) tends to a different one along each way of approaching the point. We
//   return the bisector nearest N, N's part perpendicular to L, normalized. It is one of those
//   limits, and the one with the largest N·H, so (N·H)^n never drops out at the degenerate
//   point itself. Where Blinn's term can be seen at all there (N·L ≥ 0 and N·V = −N·L ≥ 0,
//   i.e. light and eye both on the horizon), N is perpendicular to L and this is N itself, the
//   limit as L and V rise from the horizon towards N. With N along L (nothing bisects nearer
//   N than anything else, N·H = 0 for every bisector) any unit vector perpendicular to L is
//   returned.
//
// The result is unit length to a few ulp and never NaN for finite inputs.

vec3 tam_blinn_normalize_or_zero(vec3 v) {
    float m = max(abs(v.x), max(abs(v.y), abs(v.z)));
    if (!(m > 0.0)) return vec3(0.0);
    vec3 s = v / m;  // largest component ±1: dot(s, s) is in [1, 3]
    return s * inversesqrt(dot(s, s));
}

vec3 tam_blinn_half_vector(vec3 L, vec3 V, vec3 N) {
    vec3 h = tam_blinn_normalize_or_zero(L + V);
    if (h != vec3(0.0)) return h;
    // L = −V: the bisector nearest N. Below 2^-12 of N's length left perpendicular to L, that
    // part is mostly rounding of N·L ≈ ±1 and N·H is 0 within 2^-12 whichever bisector is
    // returned, so take a fixed perpendicular instead.
    vec3 p = N - dot(N, L) * L;
    if (length(p) > 2.44140625e-4 * length(N)) return tam_blinn_normalize_or_zero(p);
    vec3 axis = abs(L.x) < 0.5 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
    return tam_blinn_normalize_or_zero(cross(L, axis));  // |cross| ≥ 1/2 for unit L
}

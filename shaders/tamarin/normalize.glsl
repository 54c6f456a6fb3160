// Normalising interpolated normals and view vectors without NaN. normalize(v) is v·inversesqrt
// (v·v): for a zero vector (a degenerate or zero normal in a user's mesh) that is 0·inf = NaN,
// and for a vector below ~1e-19 v·v underflows to 0 with the same result. Scaling by the
// largest component first keeps v·v in [1, 3]; a vector with nothing left takes `fallback`.
vec3 tam_safe_normalize(vec3 v, vec3 fallback) {
    float m = max(abs(v.x), max(abs(v.y), abs(v.z)));
    if (!(m > 0.0) || isinf(m)) return fallback;
    vec3 s = v / m;
    return s * inversesqrt(dot(s, s));
}

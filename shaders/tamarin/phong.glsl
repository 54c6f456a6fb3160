// Phong lighting as the thesis writes it (seed §2.3):
//     I = Ia·ka + Id·kd·(L·N) + Is·ks·(R·V)^n
// with L·N and R·V clamped at zero (light from behind adds nothing), and the specular term only
// where the light is in front of the surface. pow(0, 0) is undefined in GLSL; the limit of x^n
// as n → 0 is 1 for x > 0, and fixed-function GL defined 0^0 = 1, so n = 0 gives a constant
// highlight Is·ks on lit surfaces, never NaN. R·V of unit vectors exceeds 1 by an ulp or two
// near the highlight's centre; x^n of that is above 1 for any n and overflows to Inf from
// n ≈ 1e9, so x is clamped to 1 too: the result is in [0, 1] for every n. For huge n the
// result is x'^n for an x' within log2's accuracy near 1 (GLSL: 2^-21 absolute, ≈ 6 ulp of x);
// a 1-ulp change of x already changes x^1e6 by 6%.

float tam_phong_specular(float r_dot_v, float n) {
    float x = clamp(r_dot_v, 0.0, 1.0);
    if (n <= 0.0) return 1.0;
    return x > 0.0 ? exp2(n * log2(x)) : 0.0;
}

struct TamPhongTerms {
    vec3 ambient_diffuse;  // Ia·ka + Id·kd·(L·N): multiplies the surface colour
    vec3 specular;         // Is·ks·(R·V)^n: added on top
};

// N, L, V unit length, in one space (eye or world).
TamPhongTerms tam_phong(vec3 N, vec3 L, vec3 V, vec3 Ia, vec3 Id, vec3 Is, vec3 ka, vec3 kd,
                        vec3 ks, float n) {
    float l_dot_n = dot(L, N);
    vec3 R = reflect(-L, N);
    TamPhongTerms t;
    t.ambient_diffuse = Ia * ka + Id * kd * max(l_dot_n, 0.0);
    t.specular = l_dot_n > 0.0 ? Is * ks * tam_phong_specular(dot(R, V), n) : vec3(0.0);
    return t;
}

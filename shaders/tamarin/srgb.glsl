// The sRGB transfer functions (IEC 61966-2-1), exactly as the standard's piecewise curve:
//     linear = c / 12.92                      for c ≤ 0.04045
//     linear = ((c + 0.055) / 1.055)^2.4      otherwise
// and its inverse (the threshold 0.0031308 is the standard's own). Negative values are mapped
// by odd symmetry, as extended-range sRGB (scRGB) does, so a negative value from filtering or
// a wide-gamut conversion gives a negative result rather than pow()'s NaN; values above 1
// follow the power segment. 8-bit sRGB textures and the sRGB framebuffer are decoded and
// encoded by GL itself; these are for values computed in a shader.

float tam_srgb_to_linear(float c) {
    float a = abs(c);
    float l = a <= 0.04045 ? a / 12.92 : pow((a + 0.055) / 1.055, 2.4);
    return c < 0.0 ? -l : l;
}

float tam_linear_to_srgb(float l) {
    float a = abs(l);
    float c = a <= 0.0031308 ? 12.92 * a : 1.055 * pow(a, 1.0 / 2.4) - 0.055;
    return l < 0.0 ? -c : c;
}

vec3 tam_srgb_to_linear(vec3 c) {
    return vec3(tam_srgb_to_linear(c.r), tam_srgb_to_linear(c.g), tam_srgb_to_linear(c.b));
}
vec3 tam_linear_to_srgb(vec3 l) {
    return vec3(tam_linear_to_srgb(l.r), tam_linear_to_srgb(l.g), tam_linear_to_srgb(l.b));
}
// Alpha is linear in both encodings.
vec4 tam_srgb_to_linear(vec4 c) { return vec4(tam_srgb_to_linear(c.rgb), c.a); }
vec4 tam_linear_to_srgb(vec4 l) { return vec4(tam_linear_to_srgb(l.rgb), l.a); }

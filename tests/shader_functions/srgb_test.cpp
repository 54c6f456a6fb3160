// tam_srgb_to_linear / tam_linear_to_srgb (shaders/tamarin/srgb.glsl) against the exact
// piecewise sRGB curve (IEC 61966-2-1) in double: all 256 8-bit codes, [0, 1] densely, the
// segment thresholds, and values outside [0, 1].
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "glsl_harness.h"

namespace tamarin::testing {
namespace {

using F1 = std::array<float, 1>;
using F2 = std::array<float, 2>;

class ShaderFunctionSrgb : public ShaderFunctionTest {};

GlslKernel kernel() {
    return {"srgb", {"tamarin/srgb.glsl"},
            "float x = load1(0);\n"
            "store(0, vec2(tam_srgb_to_linear(x), tam_linear_to_srgb(x)));\n"};
}

double decode(double c) {
    const double a = std::fabs(c);
    const double l = a <= 0.04045 ? a / 12.92 : std::pow((a + 0.055) / 1.055, 2.4);
    return std::copysign(l, c);
}
double encode(double l) {
    const double a = std::fabs(l);
    const double c = a <= 0.0031308 ? 12.92 * a : 1.055 * std::pow(a, 1.0 / 2.4) - 0.055;
    return std::copysign(c, l);
}

// Decoding, power segment: (a + 0.055) / 1.055 is within 3 ulp (an addition, a division of
// 2.5 ulp in GLSL), which the exponent 2.4 turns into 7.2 ulp; pow is exp2(2.4·log2(y)) with
// log2 within 2^-21 absolute on [0.5, 1] and 3 ulp of |log2 y| ≤ 3.5 below, ≤ 17 ulp of the
// result after ×2.4·ln 2, and exp2 within 3 + 2·|E| ≤ 20 ulp. Linear segment: one division,
// 2.5 ulp; at the threshold the standard's two segments differ by 4e-10 (2 ulp of 0.0031).
// GLSL's rules allow ≈ 45 ulp of 2^-23 relative, i.e. ≤ 90 ulp of the result.
constexpr double k_decode_ulp_bound = 96.0;
// Encoding: pow(a, 1/2.4) is within ≈ 18·2^-23 relative (log2 and exp2 as above, |E| ≤ 3.5),
// and 1.055·p − 0.055 turns that into an absolute error ≤ 1.055·18·2^-23 ≈ 2.3e-6 (the result
// is near 0.04 where it cancels, so this is absolute, not ulp); the linear segment is ½ ulp.
// 2^-18 is 1/1000 of an 8-bit step.
constexpr double k_encode_abs_bound = 0x1p-18;

struct Figures {
    double decode_max_ulp = 0.0;
    double encode_max_abs = 0.0;
    int nan_or_inf = 0;
    int over_bound = 0;
};

Figures measure(const std::vector<F1>& in, const std::vector<F2>& out) {
    Figures f;
    for (std::size_t i = 0; i < in.size(); ++i) {
        const double x = in[i][0];
        if (!is_finite(out[i][0]) || !is_finite(out[i][1])) {
            ++f.nan_or_inf;
            continue;
        }
        const double d_ulp = ulp_error(out[i][0], decode(x));
        const double e_abs = std::fabs(out[i][1] - encode(x));
        f.decode_max_ulp = std::max(f.decode_max_ulp, d_ulp);
        f.encode_max_abs = std::max(f.encode_max_abs, e_abs);
        // Above 1 (HDR) the encoding's absolute bound grows with the result, as its error is
        // relative to 1.055·p there.
        if (d_ulp > k_decode_ulp_bound || e_abs > k_encode_abs_bound * std::max(1.0, std::fabs(encode(x)))) ++f.over_bound;
    }
    return f;
}

std::string describe(const char* what, const Figures& f, std::size_t n) {
    char text[200];
    std::snprintf(text, sizeof text, "%s: to-linear max %.1f ulp, to-sRGB max abs %.3g, NaN/Inf %d, over bound %d (of %zu)", what,
                  f.decode_max_ulp, f.encode_max_abs, f.nan_or_inf, f.over_bound, n);
    return text;
}

void expect_clean(const Figures& f) {
    EXPECT_EQ(f.nan_or_inf, 0);
    EXPECT_EQ(f.over_bound, 0);
}

TEST_F(ShaderFunctionSrgb, EveryEightBitCode) {
    std::vector<F1> in;
    for (int k = 0; k < 256; ++k) in.push_back({static_cast<float>(k / 255.0)});
    auto run = run_glsl<F2>(kernel(), in);
    ASSERT_TRUE(run.ok()) << run.failure;
    const Figures f = measure(in, run.values);
    print_figure(describe("sRGB, 256 codes", f, in.size()));
    expect_clean(f);
    // Decoding code k and encoding the result must give code k back (round to nearest).
    std::vector<F1> linear;
    for (const auto& v : run.values) linear.push_back({v[0]});
    auto back = run_glsl<F2>(kernel(), linear);
    ASSERT_TRUE(back.ok()) << back.failure;
    int mismatches = 0;
    for (int k = 0; k < 256; ++k) mismatches += std::lround(back.values[static_cast<std::size_t>(k)][1] * 255.0f) == k ? 0 : 1;
    print_figure("sRGB, 256 codes: decode then encode, codes changed " + std::to_string(mismatches));
    EXPECT_EQ(mismatches, 0);
}

TEST_F(ShaderFunctionSrgb, DenselyAcrossZeroOne) {
    std::vector<F1> in;
    for (int i = 0; i <= 1 << 16; ++i) in.push_back({static_cast<float>(i) / static_cast<float>(1 << 16)});
    for (double e = -12.0; e < 0.0; e += 1.0 / 64.0) in.push_back({static_cast<float>(std::pow(10.0, e))});
    // Each segment threshold and its float neighbours.
    for (float t : {0.04045f, 0.0031308f}) {
        float lo = t, hi = t;
        for (int k = 0; k < 4; ++k) {
            in.push_back({lo}), in.push_back({hi});
            lo = std::nextafter(lo, 0.0f), hi = std::nextafter(hi, 1.0f);
        }
    }
    auto run = run_glsl<F2>(kernel(), in);
    ASSERT_TRUE(run.ok()) << run.failure;
    const Figures f = measure(in, run.values);
    print_figure(describe("sRGB, [0,1] dense + thresholds", f, in.size()));
    expect_clean(f);
    // Monotonic, as a transfer function must be: no reordering of nearby values.
    int reversals = 0;
    for (std::size_t i = 1; i <= (1u << 16); ++i)
        reversals += (run.values[i][0] < run.values[i - 1][0] || run.values[i][1] < run.values[i - 1][1]) ? 1 : 0;
    EXPECT_EQ(reversals, 0);
}

TEST_F(ShaderFunctionSrgb, OutsideZeroOneIsOddAndFinite) {
    // Negative values (filter ringing, wide-gamut conversions) mirror the curve instead of
    // pow()'s NaN; values above 1 (HDR) follow the power segment.
    std::vector<F1> in;
    for (float x : {0.0f, 1e-6f, 0.002f, 0.04f, 0.5f, 1.0f, 1.5f, 4.0f, 100.0f, 65504.0f}) {
        in.push_back({x});
        in.push_back({-x});
    }
    auto run = run_glsl<F2>(kernel(), in);
    ASSERT_TRUE(run.ok()) << run.failure;
    const Figures f = measure(in, run.values);
    print_figure(describe("sRGB, outside [0,1]", f, in.size()));
    expect_clean(f);
    for (std::size_t i = 0; i + 1 < in.size(); i += 2) {  // exactly odd: f(−x) = −f(x)
        EXPECT_EQ(run.values[i + 1][0], -run.values[i][0]) << in[i][0];
        EXPECT_EQ(run.values[i + 1][1], -run.values[i][1]) << in[i][0];
    }
}

}  // namespace
}  // namespace tamarin::testing

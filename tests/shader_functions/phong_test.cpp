// tam_phong_specular (shaders/tamarin/phong.glsl), (R·V)^n, against pow() in double, with the
// hard cases: pow(0, 0), negative R·V, R·V a rounding above 1, and huge exponents.
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "glsl_harness.h"

namespace tamarin::testing {
namespace {

using Input = std::array<float, 2>;  // R·V, n
using Output = std::array<float, 1>;

class ShaderFunctionPhong : public ShaderFunctionTest {};

GlslKernel stable_kernel() {
    return {"phong_specular", {"tamarin/phong.glsl"}, "store(0, tam_phong_specular(load1(0), load1(1)));\n"};
}
// The textbook form: clamp at zero, then pow().
GlslKernel naive_kernel() {
    return {"phong_naive", {}, "store(0, pow(max(load1(0), 0.0), load1(1)));\n"};
}

// What the highlight should be. R·V is a cosine: below 0 the light is reflected away (0), and
// above 1 only by rounding, so it counts as 1. n ≤ 0 is the constant highlight of the 0^0 = 1
// convention (fixed-function GL's), never NaN.
double reference(const Input& in) {
    const double x = in[0], n = in[1];
    if (n <= 0.0) return 1.0;
    if (x <= 0.0) return 0.0;
    return std::pow(std::min(x, 1.0), n);
}

// The error GLSL 4.50's precision rules (§4.7.1) allow exp2(n·log2(x)), as |ln y − ln ref|:
// log2 is within 2^-21 absolute on [0.5, 2] and 3 ulp elsewhere, the product n·log2(x) is
// rounded once, and exp2 is within 3 + 2·|E| ulp. Near x = 1 the first term dominates: the
// result is x'^n for an x' within 2^-21·ln2 (≈ 6 ulp) of x, the best a conforming log2 allows.
double allowed_log_error(double x, double n) {
    const double e = std::fabs(n * std::log2(x));
    const double log2_error = (x >= 0.5 && x <= 2.0) ? 0x1p-21 : 3.0 * 0x1p-23 * std::fabs(std::log2(x));
    return std::log(2.0) * (n * log2_error + e * 0x1p-24) + (3.0 + 2.0 * e) * 0x1p-23;
}

struct Figures {
    int nan_or_inf = 0;
    int out_of_range = 0;       // finite but outside [0, 1]
    int over_bound = 0;
    double max_abs_error = 0.0;  // finite results
    double max_bound_used = 0.0;  // |ln y − ln ref| / allowed, where both are normal
};

Figures measure(const std::vector<Input>& in, const std::vector<Output>& out) {
    Figures f;
    constexpr double smallest_normal = 0x1p-126;
    for (std::size_t i = 0; i < in.size(); ++i) {
        const float y = out[i][0];
        if (!is_finite(y)) {
            ++f.nan_or_inf;
            continue;
        }
        if (y < 0.0f || y > 1.0f) ++f.out_of_range;
        const double ref = reference(in[i]);
        f.max_abs_error = std::max(f.max_abs_error, std::fabs(y - ref));
        const double x = in[i][0], n = in[i][1];
        if (n <= 0.0 || x <= 0.0 || x >= 1.0) {  // 0, 1 and the clamps: exact
            if (static_cast<double>(y) != ref) ++f.over_bound;
            continue;
        }
        if (ref < smallest_normal) {  // subnormal results may be flushed to zero
            if (y > 0x1p-125) ++f.over_bound;
            continue;
        }
        const double allowed = allowed_log_error(x, n);
        if (y == 0.0f) {  // flushed: only right if the bound reaches below the normal range
            if (std::log(ref) - allowed > std::log(smallest_normal)) ++f.over_bound;
            continue;
        }
        const double used = std::fabs(std::log(y / ref)) / allowed;
        if (used > 1.0) ++f.over_bound;
        f.max_bound_used = std::max(f.max_bound_used, used);
    }
    return f;
}

std::string describe(const char* what, const Figures& f, std::size_t n) {
    char text[240];
    std::snprintf(text, sizeof text,
                  "%s: max abs error %.3g, spec bound used %.2f, over bound %d, NaN/Inf %d, outside [0,1] %d (of %zu)",
                  what, f.max_abs_error, f.max_bound_used, f.over_bound, f.nan_or_inf, f.out_of_range, n);
    return text;
}

void expect_clean(const Figures& f) {
    EXPECT_EQ(f.nan_or_inf, 0);
    EXPECT_EQ(f.out_of_range, 0);
    EXPECT_EQ(f.over_bound, 0);
}

GlslRun<Output> run(const GlslKernel& kernel, const std::vector<Input>& in) { return run_glsl<Output>(kernel, in); }

const float k_one_below = std::nextafter(1.0f, 0.0f);
const float k_two_below = std::nextafter(k_one_below, 0.0f);
const float k_one_above = std::nextafter(1.0f, 2.0f);
const float k_two_above = std::nextafter(k_one_above, 2.0f);

TEST_F(ShaderFunctionPhong, MatchesPowForUsualExponents) {
    std::vector<Input> in;
    for (float n : {0.5f, 1.0f, 2.0f, 4.0f, 8.0f, 16.0f, 32.0f, 64.0f, 128.0f}) {
        for (int i = -1000; i <= 1000; ++i) in.push_back({static_cast<float>(i) / 1000.0f, n});
        for (float x : {k_two_below, k_one_below, 1.0f}) in.push_back({x, n});
    }
    auto r = run(stable_kernel(), in);
    ASSERT_TRUE(r.ok()) << r.failure;
    const Figures f = measure(in, r.values);
    print_figure(describe("phong specular, n in [0.5, 128]", f, in.size()));
    expect_clean(f);
}

TEST_F(ShaderFunctionPhong, ZeroToTheZeroIsOne) {
    // pow(0, 0) is undefined in GLSL; the convention is 1 for n = 0 whatever R·V is, and a
    // positive n however small gives 0 at R·V = 0.
    const std::vector<Input> in = {{0.0f, 0.0f},   {-0.0f, 0.0f}, {0.0f, -0.0f}, {-1.0f, 0.0f},
                                   {1e-45f, 0.0f}, {0.5f, 0.0f},  {1.0f, 0.0f},  {0.0f, 1e-30f},
                                   {0.0f, 1e-38f}, {0.5f, -1.0f}};
    auto r = run(stable_kernel(), in);
    ASSERT_TRUE(r.ok()) << r.failure;
    for (std::size_t i = 0; i < in.size(); ++i)
        EXPECT_EQ(static_cast<double>(r.values[i][0]), reference(in[i])) << "x " << in[i][0] << " n " << in[i][1];
    const Figures f = measure(in, r.values);
    print_figure(describe("phong specular, pow(0,0) and n <= 0", f, in.size()));
    expect_clean(f);
}

TEST_F(ShaderFunctionPhong, NegativeReflectionGivesNoHighlight) {
    std::vector<Input> in;
    for (float x : {-1.0f, -0.5f, -1e-7f, -1e-38f, -0.0f, std::nextafter(-1.0f, -2.0f)})
        for (float n : {0.5f, 1.0f, 128.0f, 1e4f, 1e30f}) in.push_back({x, n});
    auto r = run(stable_kernel(), in);
    ASSERT_TRUE(r.ok()) << r.failure;
    for (std::size_t i = 0; i < in.size(); ++i) EXPECT_EQ(r.values[i][0], 0.0f) << in[i][0] << " " << in[i][1];
    const Figures f = measure(in, r.values);
    print_figure(describe("phong specular, R.V < 0", f, in.size()));
    expect_clean(f);
}

std::vector<Input> huge_exponent_inputs() {
    std::vector<Input> in;
    for (float n : {1e4f, 1e6f, 1e9f, 1e30f, std::numeric_limits<float>::max()})
        for (float x : {0.0f, 1e-30f, 0.5f, 0.9f, 0.99f, 0.999f, 0.9999f, 0.99999f, 0.999999f,
                        k_two_below, k_one_below, 1.0f, k_one_above, k_two_above, 1.001f})
            in.push_back({x, n});
    return in;
}

TEST_F(ShaderFunctionPhong, HugeExponentsStayInZeroOne) {
    // R·V a rounding above 1 is what dot() of two unit vectors gives near the highlight's
    // centre; x^n for such x overflows from n ≈ 1e9 on and exceeds 1 for every n.
    const auto in = huge_exponent_inputs();
    auto r = run(stable_kernel(), in);
    ASSERT_TRUE(r.ok()) << r.failure;
    const Figures f = measure(in, r.values);
    print_figure(describe("phong specular, n = 1e4 ... FLT_MAX", f, in.size()));
    expect_clean(f);
    double worst_1e6 = 0.0;  // the accuracy GLSL's log2 leaves at n = 1e6, for the record
    for (std::size_t i = 0; i < in.size(); ++i)
        if (in[i][1] == 1e6f) worst_1e6 = std::max(worst_1e6, std::fabs(r.values[i][0] - reference(in[i])));
    char text[120];
    std::snprintf(text, sizeof text, "phong specular, n = 1e6: max abs error %.3g (log2 near 1 limits it)", worst_1e6);
    print_figure(text);
}

TEST_F(ShaderFunctionPhong, NaivePowFailsTheHardCases) {
    std::vector<Input> in = huge_exponent_inputs();
    for (float x : {0.0f, -0.0f, -0.5f}) in.push_back({x, 0.0f});
    auto r = run(naive_kernel(), in);
    ASSERT_TRUE(r.ok()) << r.failure;
    const Figures f = measure(in, r.values);
    int nan = 0;
    for (const auto& v : r.values) nan += std::isnan(v[0]) ? 1 : 0;
    char text[80];
    std::snprintf(text, sizeof text, ", of which NaN %d; pow(0, 0) = %g", nan, r.values[in.size() - 3][0]);
    print_figure(describe("phong specular, naive pow(max(x,0),n), hard cases", f, in.size()) + text);
    // (1 + ulp)^1e30 overflows in any arithmetic; pow(0, 0) is left undefined by GLSL, so
    // only the overflow is certain on every driver.
    EXPECT_GE(f.nan_or_inf + f.out_of_range, 1);
}

}  // namespace
}  // namespace tamarin::testing

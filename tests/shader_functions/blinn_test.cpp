// tam_blinn_half_vector (shaders/tamarin/blinn.glsl) against normalize(L + V) in double, with
// the hard case L = −V (0/0 in the textbook form) and L nearly −V.
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

#include "glsl_harness.h"

namespace tamarin::testing {
namespace {

using Input = std::array<float, 9>;  // L, V, N
using Output = std::array<float, 3>;

class ShaderFunctionBlinn : public ShaderFunctionTest {};

GlslKernel stable_kernel() {
    return {"blinn_half_vector", {"tamarin/blinn.glsl"},
            "store(0, tam_blinn_half_vector(load3(0), load3(3), load3(6)));\n"};
}
GlslKernel naive_kernel() { return {"blinn_naive", {}, "store(0, normalize(load3(0) + load3(3)));\n"}; }

glm::dvec3 part(const Input& in, int k) { return {in[3 * k], in[3 * k + 1], in[3 * k + 2]}; }
glm::dvec3 as_dvec(const Output& o) { return {o[0], o[1], o[2]}; }
std::array<float, 3> to_float(const glm::dvec3& d) {
    return {static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z)};
}
Input make(const std::array<float, 3>& l, const std::array<float, 3>& v, const std::array<float, 3>& n) {
    return {l[0], l[1], l[2], v[0], v[1], v[2], n[0], n[1], n[2]};
}

glm::dvec3 random_unit(std::mt19937& rng) {
    std::normal_distribution<double> g;
    for (;;) {
        const glm::dvec3 d(g(rng), g(rng), g(rng));
        if (glm::length(d) > 1e-3) return glm::normalize(d);
    }
}

// Angular error bound away from L = −V: L + V is rounded once per component (½ ulp), the
// scaling by the largest component once more, and inversesqrt (2 ulp in GLSL) and the product
// once; the direction moves by at most a few ulp of 1. 2^-21 rad is 8 ulp.
constexpr double k_angle_bound = 0x1p-21;
// |H| − 1: dot() of the scaled vector (3 roundings), inversesqrt (2 ulp), the product (½ ulp).
constexpr double k_length_bound = 0x1p-21;

struct Figures {
    double max_angle = 0.0;
    double max_length_error = 0.0;
    int nan_or_inf = 0;
    int over_bound = 0;
};

void count(Figures& f, const Output& h, double angle, double angle_bound) {
    if (!is_finite(h[0]) || !is_finite(h[1]) || !is_finite(h[2])) {
        ++f.nan_or_inf;
        return;
    }
    const double length_error = std::fabs(glm::length(as_dvec(h)) - 1.0);
    f.max_angle = std::max(f.max_angle, angle);
    f.max_length_error = std::max(f.max_length_error, length_error);
    if (!(angle <= angle_bound) || length_error > k_length_bound) ++f.over_bound;
}

// The half vector the inputs as given define, and how far from it H may be. Where the float
// sum L + V is not 0, its direction (the double sum of two floats is exact). Where it is 0, the
// bisector nearest N, N − (N·L)L, normalized (blinn.glsl says why): that part of N is computed
// in float with an error of a few ulp of |N| = 1, so its direction is good to
// 4·2^-24 / |N − (N·L)L| plus the normalisation's bound; below 2^-12 of |N| (blinn.glsl's
// cut-off) any perpendicular to L will do.
struct HalfVectorTruth {
    glm::dvec3 direction{0.0};  // 0: any unit vector perpendicular to L
    double bound = 0.0;         // on the angle from `direction`, and on |H·L| where L = −V
    bool opposite = false;      // L = −V exactly
};

HalfVectorTruth expected_half_vector(const Input& in) {
    const glm::dvec3 l = part(in, 0), sum = l + part(in, 1), n = part(in, 2);
    if (sum != glm::dvec3(0.0)) return {sum, k_angle_bound, false};
    const glm::dvec3 p = n - glm::dot(n, l) * l;
    const double p_length = glm::length(p);
    if (p_length <= 0x1p-12 * glm::length(n)) return {glm::dvec3(0.0), k_angle_bound, true};
    return {p, 4.0 * 0x1p-24 / p_length + k_angle_bound, true};
}

Figures measure(const std::vector<Input>& in, const std::vector<Output>& out, double* max_perpendicular = nullptr) {
    Figures f;
    for (std::size_t i = 0; i < in.size(); ++i) {
        const HalfVectorTruth e = expected_half_vector(in[i]);
        const glm::dvec3 h = as_dvec(out[i]);
        const double angle = e.direction == glm::dvec3(0.0) ? 0.0 : angle_between(h, e.direction);
        count(f, out[i], angle, e.bound);
        if (e.opposite) {
            const double perpendicular = std::fabs(glm::dot(h, part(in[i], 0)));  // bisects L and −L
            if (!(perpendicular <= e.bound)) ++f.over_bound;
            if (max_perpendicular) *max_perpendicular = std::max(*max_perpendicular, perpendicular);
        }
    }
    return f;
}

std::string describe(const char* what, const Figures& f, std::size_t n) {
    char text[200];
    std::snprintf(text, sizeof text, "%s: max angle error %.3g rad, max | |H|-1 | %.3g, NaN/Inf %d, over bound %d (of %zu)",
                  what, f.max_angle, f.max_length_error, f.nan_or_inf, f.over_bound, n);
    return text;
}

TEST_F(ShaderFunctionBlinn, MatchesNormalizedSumForRandomVectors) {
    std::mt19937 rng(7);
    std::vector<Input> in;
    for (int i = 0; i < 20000; ++i)
        in.push_back(make(to_float(random_unit(rng)), to_float(random_unit(rng)), to_float(random_unit(rng))));
    auto run = run_glsl<Output>(stable_kernel(), in);
    ASSERT_TRUE(run.ok()) << run.failure;
    const Figures f = measure(in, run.values);
    print_figure(describe("blinn half vector, random L, V", f, in.size()));
    EXPECT_EQ(f.nan_or_inf, 0);
    EXPECT_EQ(f.over_bound, 0);
}

TEST_F(ShaderFunctionBlinn, NearlyOppositeStillHasADirection) {
    // V = −L turned by a tiny angle, or with one component an ulp off, or with components so
    // small that dot(L + V, L + V) underflows: L + V is tiny but (mostly) not 0, so its
    // direction is defined and must be found to the same few ulp (it is ill-conditioned in L
    // and V, not in L + V, which is what the bound is measured against). Turns of 3e-8 rad
    // often round to V = −L exactly, which is then held to the L = −V rule.
    std::mt19937 rng(11);
    std::vector<Input> in;
    for (int i = 0; i < 2000; ++i) {
        const glm::dvec3 l = random_unit(rng), n = random_unit(rng);
        const glm::dvec3 side = glm::normalize(glm::cross(l, random_unit(rng)));
        for (double delta : {1e-3, 1e-5, 1e-7, 3e-8}) {
            const glm::dvec3 v = glm::normalize(-l * std::cos(delta) + side * std::sin(delta));
            in.push_back(make(to_float(l), to_float(v), to_float(n)));
        }
        auto lf = to_float(l), vf = lf;
        for (float& c : vf) c = -c;
        vf[static_cast<std::size_t>(i % 3)] = std::nextafter(vf[static_cast<std::size_t>(i % 3)], 2.0f);
        in.push_back(make(lf, vf, to_float(n)));
    }
    for (float tiny : {1e-20f, 1e-31f, 1e-37f})
        in.push_back(make({tiny, 0.0f, 1.0f}, {0.0f, 0.0f, -1.0f}, {0.0f, 1.0f, 0.0f}));
    auto run = run_glsl<Output>(stable_kernel(), in);
    ASSERT_TRUE(run.ok()) << run.failure;
    const Figures f = measure(in, run.values);
    print_figure(describe("blinn half vector, L nearly -V", f, in.size()));
    EXPECT_EQ(f.nan_or_inf, 0);
    EXPECT_EQ(f.over_bound, 0);
}

TEST_F(ShaderFunctionBlinn, ExactlyOppositeGivesTheBisectorNearestN) {
    // Grazing light and eye (N ⊥ L) must give N itself, and N along L any perpendicular.
    std::mt19937 rng(13);
    std::vector<Input> in;
    for (int i = 0; i < 5000; ++i) {
        const glm::dvec3 l = random_unit(rng);
        glm::dvec3 n = random_unit(rng);
        if (i % 5 == 0) n = glm::normalize(glm::cross(l, n));  // grazing: N ⊥ L
        if (i % 97 == 0) n = (i % 2 == 0) ? l : -l;            // N along L
        auto lf = to_float(l), vf = lf;
        for (float& c : vf) c = -c;
        in.push_back(make(lf, vf, to_float(n)));
    }
    auto run = run_glsl<Output>(stable_kernel(), in);
    ASSERT_TRUE(run.ok()) << run.failure;
    double max_perpendicular = 0.0;
    const Figures f = measure(in, run.values, &max_perpendicular);
    char text[40];
    std::snprintf(text, sizeof text, ", max |H.L| %.3g", max_perpendicular);
    print_figure(describe("blinn half vector, L = -V exactly", f, in.size()) + text);
    EXPECT_EQ(f.nan_or_inf, 0);
    EXPECT_EQ(f.over_bound, 0);
}

TEST_F(ShaderFunctionBlinn, NaiveNormalizeFailsWhenLIsMinusV) {
    std::mt19937 rng(17);
    std::vector<Input> in;
    for (int i = 0; i < 100; ++i) {
        auto lf = to_float(random_unit(rng)), vf = lf;
        for (float& c : vf) c = -c;
        in.push_back(make(lf, vf, to_float(random_unit(rng))));
    }
    for (float tiny : {1e-20f, 1e-31f, 1e-37f})
        in.push_back(make({tiny, 0.0f, 1.0f}, {0.0f, 0.0f, -1.0f}, {0.0f, 1.0f, 0.0f}));
    auto run = run_glsl<Output>(naive_kernel(), in);
    ASSERT_TRUE(run.ok()) << run.failure;
    int nan_or_inf = 0, not_unit = 0;
    for (const auto& h : run.values) {
        if (!is_finite(h[0]) || !is_finite(h[1]) || !is_finite(h[2])) ++nan_or_inf;
        else if (std::fabs(glm::length(as_dvec(h)) - 1.0) > 0.5) ++not_unit;
    }
    char text[160];
    std::snprintf(text, sizeof text, "blinn half vector, naive normalize(L+V), L = -V or tiny sum: NaN/Inf %d, not unit %d (of %zu)",
                  nan_or_inf, not_unit, in.size());
    print_figure(text);
    // normalize(0) is undefined in GLSL: whatever it returns, it cannot be a unit bisector for
    // all of these (0·inversesqrt(0) is NaN in IEEE arithmetic).
    EXPECT_GE(nan_or_inf + not_unit, 100);
}

}  // namespace
}  // namespace tamarin::testing

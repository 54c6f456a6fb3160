// tam_sphere_map_coords (shaders/tamarin/sphere_map.glsl) against a double reference, with the
// hard case of R → (0, 0, −1), where the seed's m = 2·sqrt(Rx² + Ry² + (Rz + 1)²) goes to 0.
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <initializer_list>
#include <optional>
#include <random>

#include "glsl_harness.h"

namespace tamarin::testing {
namespace {

using Vec3f = std::array<float, 3>;
using Vec2f = std::array<float, 2>;

class ShaderFunctionSphereMap : public ShaderFunctionTest {};

// The seed's formula, written as printed.
const char* k_naive = R"(
vec2 naive_sphere_map_coords(vec3 R) {
    float m = 2.0 * sqrt(R.x * R.x + R.y * R.y + (R.z + 1.0) * (R.z + 1.0));
    return vec2(R.x / m + 0.5, R.y / m + 0.5);
}
)";

GlslKernel stable_kernel() {
    return {"sphere_map_stable", {"tamarin/sphere_map.glsl"}, "store(0, tam_sphere_map_coords(load3(0)));\n"};
}
GlslKernel naive_kernel() {
    return {"sphere_map_naive", {}, "store(0, naive_sphere_map_coords(load3(0)));\n", k_naive};
}

// The sphere map of the direction of R, independent of the formula under test: the map's
// normal bisects R and the viewer axis +Z, so it lies at sin(θ/2) from the centre, θ being
// R's angle from +Z, towards (Rx, Ry). hypot and atan2 keep it accurate for tiny Rx, Ry and
// for R of any length. Empty where the direction of (Rx, Ry) is undefined on the rim.
std::optional<glm::dvec2> reference(const glm::dvec3& r) {
    const double x = r.x, y = r.y, z = r.z;
    const double xy = std::hypot(x, y);
    if (xy == 0.0) {
        if (z > 0.0) return glm::dvec2(0.5);
        return std::nullopt;  // exactly (0, 0, −|R|): every rim point is a limit
    }
    const double radius = std::sin(0.5 * std::atan2(xy, z));
    return glm::dvec2(0.5 + 0.5 * radius * x / xy, 0.5 + 0.5 * radius * y / xy);
}

std::optional<glm::dvec2> reference(const Vec3f& r) { return reference(glm::dvec3(r[0], r[1], r[2])); }

Vec3f to_float(const glm::dvec3& d) {
    return {static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z)};
}

std::vector<Vec3f> random_directions(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> g;
    std::vector<Vec3f> out;
    while (out.size() < n) {
        const glm::dvec3 d(g(rng), g(rng), g(rng));
        if (glm::length(d) > 1e-3) out.push_back(to_float(glm::normalize(d)));
    }
    return out;
}

// Directions at each angle from −Z in 16 azimuths, each also with Rz moved by ±1 and ±2 ulp
// (reflect() of normalized vectors is unit length only to a few ulp, and near −Z that error
// is all in Rz + 1, the quantity the seed's formula divides by) and scaled by 3 (R of any
// length has the direction's coordinates).
std::vector<Vec3f> around_back(std::initializer_list<double> angles) {
    std::vector<Vec3f> out;
    for (double a : angles)
        for (int k = 0; k < 16; ++k) {
            const double azimuth = 2.0 * std::numbers::pi * (k + 0.25) / 16.0;
            const Vec3f r = to_float({std::sin(a) * std::cos(azimuth), std::sin(a) * std::sin(azimuth), -std::cos(a)});
            out.push_back(r);
            for (float towards : {0.0f, -2.0f}) {  // |R| a little below 1, then above
                float z = r[2];
                for (int step = 0; step < 2; ++step) {
                    z = std::nextafter(z, towards);
                    out.push_back({r[0], r[1], z});
                }
            }
            out.push_back({r[0] * 3.0f, r[1] * 3.0f, r[2] * 3.0f});
        }
    return out;
}

// From 0.1 rad down to where Rx, Ry are the smallest normal floats.
std::vector<Vec3f> near_back_directions() {
    return around_back({1e-1, 1e-2, 1e-3, 3e-4, 1e-4, 1e-5, 1e-6, 3e-7, 1e-7, 5e-8, 1e-8, 1e-10,
                        1e-15, 1e-20, 1e-30, 1e-37});
}

// (0, 0, −1) itself, signed zeros, other lengths, lengths that are 1 only to an ulp, and
// directions whose Rx, Ry are subnormal: GLSL lets the device flush those to 0, so for the
// shader they may be exactly (0, 0, Rz).
std::vector<Vec3f> singular_directions() {
    std::vector<Vec3f> out = around_back({1e-39, 1e-42, 1e-45});
    out.insert(out.end(), {{0.0f, 0.0f, -1.0f},  {-0.0f, 0.0f, -1.0f}, {0.0f, -0.0f, -1.0f},
            {-0.0f, -0.0f, -1.0f}, {0.0f, 0.0f, -0.5f},  {0.0f, 0.0f, -2.0f},
            {0.0f, 0.0f, -1e-30f}, {0.0f, 0.0f, -1e30f}, {0.0f, 0.0f, std::nextafter(-1.0f, 0.0f)},
            {0.0f, 0.0f, std::nextafter(-1.0f, -2.0f)}});
    return out;
}

struct Figures {
    double max_error = 0.0;  // over finite results with a reference
    int nan_or_inf = 0;
    int out_of_range = 0;     // a coordinate outside [0, 1]
};

Figures measure(const std::vector<Vec3f>& in, const std::vector<Vec2f>& out) {
    Figures f;
    for (std::size_t i = 0; i < in.size(); ++i) {
        const Vec2f& c = out[i];
        if (!is_finite(c[0]) || !is_finite(c[1])) {
            ++f.nan_or_inf;
            continue;
        }
        if (c[0] < 0.0f || c[0] > 1.0f || c[1] < 0.0f || c[1] > 1.0f) ++f.out_of_range;
        if (auto ref = reference(in[i]))
            f.max_error = std::max({f.max_error, std::fabs(c[0] - ref->x), std::fabs(c[1] - ref->y)});
    }
    return f;
}

std::string describe(const char* what, const Figures& f, std::size_t n) {
    char text[200];
    std::snprintf(text, sizeof text, "%s: max |coord error| %.3g, NaN/Inf %d, outside [0,1] %d (of %zu)",
                  what, f.max_error, f.nan_or_inf, f.out_of_range, n);
    return text;
}

// The stable form evaluates the normal's distance from the centre as sqrt((|R| − Rz) / 2|R|)
// (behind the viewer) or |Rxy| / sqrt(2|R|(|R| + Rz)) (in front), with no cancellation, and its
// direction as a normalized (Rx, Ry) after scaling by the largest component: each of
// scale, length, division, sqrt and normalize() costs ≤ 1 ulp or so on llvmpipe, the result's
// magnitude is ≤ 1 and s = n/2 + 1/2 adds half an ulp of 1. 2^-21 (8 ulp of the coordinates'
// top binade [0.5, 1)) leaves margin for any GLSL-conformant sqrt/division.
constexpr double k_coord_bound = 0x1p-21;

TEST_F(ShaderFunctionSphereMap, MatchesReferenceOverAllDirections) {
    const auto in = random_directions(20000, 1);
    auto run = run_glsl<Vec2f>(stable_kernel(), in);
    ASSERT_TRUE(run.ok()) << run.failure;
    const Figures f = measure(in, run.values);
    print_figure(describe("sphere map, stable, random directions", f, in.size()));
    EXPECT_EQ(f.nan_or_inf, 0);
    EXPECT_EQ(f.out_of_range, 0);
    EXPECT_LE(f.max_error, k_coord_bound);
}

TEST_F(ShaderFunctionSphereMap, StableNearTheBackDirection) {
    const auto in = near_back_directions();
    auto run = run_glsl<Vec2f>(stable_kernel(), in);
    ASSERT_TRUE(run.ok()) << run.failure;
    const Figures f = measure(in, run.values);
    print_figure(describe("sphere map, stable, R -> (0,0,-1) (to 1e-37 rad)", f, in.size()));
    EXPECT_EQ(f.nan_or_inf, 0);
    EXPECT_EQ(f.out_of_range, 0);
    // The same bound as everywhere else: the stable form has no cancellation left to amplify
    // the ulp-sized length error of R into a coordinate error.
    EXPECT_LE(f.max_error, k_coord_bound);
}

TEST_F(ShaderFunctionSphereMap, ExactlyBackwardsLandsOnTheRim) {
    const auto in = singular_directions();
    auto run = run_glsl<Vec2f>(stable_kernel(), in);
    ASSERT_TRUE(run.ok()) << run.failure;
    double worst = 0.0;  // distance of the point from the rim, in units of the map's radius
    for (std::size_t i = 0; i < in.size(); ++i) {
        const Vec2f& c = run.values[i];
        ASSERT_TRUE(is_finite(c[0]) && is_finite(c[1])) << i;
        EXPECT_TRUE(c[0] >= 0.0f && c[0] <= 1.0f && c[1] >= 0.0f && c[1] <= 1.0f) << i;
        // Every rim point is a limit of the map here; whichever is chosen must be on the rim.
        worst = std::max(worst, std::fabs(std::hypot(2.0 * c[0] - 1.0, 2.0 * c[1] - 1.0) - 1.0));
    }
    char text[200];
    std::snprintf(text, sizeof text, "sphere map, stable, R = (0,0,-1)·k or subnormal Rx,Ry: NaN 0, max distance from rim %.3g (of %zu)", worst, in.size());
    print_figure(text);
    EXPECT_LE(worst, 2.0 * k_coord_bound);  // twice the coordinate bound: the radius is 2·|s − ½|
}

TEST_F(ShaderFunctionSphereMap, NaiveFormulaFailsAtTheBackDirection) {
    // The seed's formula on the same inputs, restricted to R of unit length within 2 ulp, the
    // inputs it was written for. This pins down that it does fail there (so the stable form is
    // needed), not exactly how badly on one driver.
    auto unit_only = [](const std::vector<Vec3f>& list) {
        std::vector<Vec3f> unit;
        for (const Vec3f& r : list)
            if (std::fabs(glm::length(glm::dvec3(r[0], r[1], r[2])) - 1.0) <= 2.5 * 0x1p-24) unit.push_back(r);
        return unit;
    };
    const auto near = unit_only(near_back_directions());
    const auto singular = unit_only(singular_directions());
    auto near_run = run_glsl<Vec2f>(naive_kernel(), near);
    auto singular_run = run_glsl<Vec2f>(naive_kernel(), singular);
    ASSERT_TRUE(near_run.ok() && singular_run.ok()) << near_run.failure << singular_run.failure;
    const Figures fn = measure(near, near_run.values);
    const Figures fs = measure(singular, singular_run.values);
    print_figure(describe("sphere map, naive, unit R -> (0,0,-1) (to 1e-37 rad)", fn, near.size()));
    print_figure(describe("sphere map, naive, unit R = (0,0,-1) or subnormal Rx,Ry", fs, singular.size()));
    // 0/0 at R = (0, 0, −1) is NaN in IEEE arithmetic: at least the four signed-zero
    // versions of (0, 0, −1) must come out non-finite.
    EXPECT_GE(fn.nan_or_inf + fs.nan_or_inf, 4);
    // One ulp of length error in Rz moves the coordinates far from the rim.
    EXPECT_GT(fn.max_error, 0.01);

    const auto all = random_directions(20000, 1);
    auto away = run_glsl<Vec2f>(naive_kernel(), all);
    ASSERT_TRUE(away.ok()) << away.failure;
    print_figure(describe("sphere map, naive, random directions", measure(all, away.values), all.size()));
}

// tam_sphere_map_coords_differential: the map's Jacobian at R applied to dR, the explicit
// gradients the per-fragment sphere map passes to textureGrad. Reference: central differences
// of the double reference map above, with a step of 1e-6 of the distance to the singularity
// (truncation ~1e-12 relative, rounding ~1e-10).
struct Differential {
    Vec3f r, dr;
};

GlslKernel differential_kernel() {
    return {"sphere_map_differential", {"tamarin/sphere_map.glsl"},
            "store(0, tam_sphere_map_coords_differential(load3(0), load3(3)));\n"};
}

// |r + ẑ| for the direction of R, the factor the Jacobian divides by.
double distance_from_back(const Vec3f& r) {
    const glm::dvec3 d = glm::normalize(glm::dvec3(r[0], r[1], r[2]));
    return std::sqrt(2.0 * (d.z >= 0.0 ? 1.0 + d.z : (d.x * d.x + d.y * d.y) / (1.0 - d.z)));
}

struct DifferentialFigures {
    double max_relative = 0.0;  // |error| / (|dR| / (|R|·|r + ẑ|)), the scale of the terms
    int nan_or_inf = 0;
};

DifferentialFigures measure_differential(const std::vector<Differential>& in, const std::vector<Vec2f>& out) {
    DifferentialFigures f;
    for (std::size_t i = 0; i < in.size(); ++i) {
        if (!is_finite(out[i][0]) || !is_finite(out[i][1])) {
            ++f.nan_or_inf;
            continue;
        }
        const glm::dvec3 r(in[i].r[0], in[i].r[1], in[i].r[2]), dr(in[i].dr[0], in[i].dr[1], in[i].dr[2]);
        const double h = distance_from_back(in[i].r);
        const double step = 1e-6 * h * glm::length(r) / glm::length(dr);
        // Probes in double: the inputs here never have Rx = Ry = 0, so the map is defined.
        const glm::dvec2 expected = (*reference(r + step * dr) - *reference(r - step * dr)) / (2.0 * step);
        const double scale = glm::length(dr) / (glm::length(r) * h);
        const double error = std::max(std::fabs(out[i][0] - expected.x), std::fabs(out[i][1] - expected.y));
        f.max_relative = std::max(f.max_relative, error / scale);
    }
    return f;
}

std::vector<Differential> with_differentials(const std::vector<Vec3f>& directions, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> g;
    std::vector<Differential> out;
    for (const Vec3f& r : directions) {
        // A footprint of 1e-3 of the map: well inside the ±1 clamp.
        const double size = 1e-3 * distance_from_back(r) * glm::length(glm::dvec3(r[0], r[1], r[2]));
        out.push_back({r, to_float(size * glm::normalize(glm::dvec3(g(rng), g(rng), g(rng))))});
    }
    return out;
}

TEST_F(ShaderFunctionSphereMap, DifferentialMatchesTheMapsJacobian) {
    // Random directions, and directions 0.1 … 1e-6 rad from (0, 0, −1), where the Jacobian
    // grows as 1/|r + ẑ| (closer, |dR| itself is below the smallest normal float).
    std::vector<Vec3f> directions = random_directions(20000, 2);
    for (const Vec3f& r : around_back({1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6})) directions.push_back(r);
    const auto in = with_differentials(directions, 3);
    auto run = run_glsl<Vec2f>(differential_kernel(), in);
    ASSERT_TRUE(run.ok()) << run.failure;
    const DifferentialFigures f = measure_differential(in, run.values);
    char text[200];
    std::snprintf(text, sizeof text, "sphere map differential: max |error| %.3g of |dR|/(|R||r+z|), NaN/Inf %d (of %zu)",
                  f.max_relative, f.nan_or_inf, in.size());
    print_figure(text);
    EXPECT_EQ(f.nan_or_inf, 0);
    // Each of the ~10 steps (scale, normalize, two projections, the stable 1 + rz, sqrt, the
    // division) costs an ulp or two of the terms' scale: 2^-18 (32 ulp) leaves margin.
    EXPECT_LE(f.max_relative, 0x1p-18);
}

TEST_F(ShaderFunctionSphereMap, DifferentialIsFiniteAtTheSingularity) {
    // Exactly backwards every rim point is the same direction: the footprint is the whole map
    // (±1 after the clamp), never NaN; R = 0 has no footprint.
    std::vector<Differential> in;
    for (const Vec3f& r : singular_directions()) in.push_back({r, {1e-3f, -2e-3f, 1e-3f}});
    in.push_back({{0.0f, 0.0f, 0.0f}, {1e-3f, 0.0f, 0.0f}});
    auto run = run_glsl<Vec2f>(differential_kernel(), in);
    ASSERT_TRUE(run.ok()) << run.failure;
    for (std::size_t i = 0; i < in.size(); ++i) {
        const Vec2f& g = run.values[i];
        ASSERT_TRUE(is_finite(g[0]) && is_finite(g[1])) << i;
        EXPECT_LE(std::max(std::fabs(g[0]), std::fabs(g[1])), 1.0f) << i;
    }
    EXPECT_EQ(run.values.back()[0], 0.0f);
    EXPECT_EQ(run.values.back()[1], 0.0f);
}

}  // namespace
}  // namespace tamarin::testing

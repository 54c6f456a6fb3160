// Normals under extreme non-uniform and uniform scale: transpose(inverse(m)) in float, the
// cofactor matrix in float, and tam_normal_matrix and tam_transform_normal
// (shaders/tamarin/normal_matrix.glsl), each against the exact normal directions of the float
// matrix the shader receives; and, for the record, how far that float matrix itself is from
// the transform it was rounded from, next to the host's path (normal_matrix in double,
// host/scene, uploaded as float).
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "glsl_harness.h"
#include "scene/frame_matrices.h"

namespace tamarin::testing {
namespace {

using Input = std::array<float, 21>;   // mat3 column-major, the normal, the host's normal matrix
using Output = std::array<float, 15>;  // unit normals: the four forms, then the host's path

class ShaderFunctionNormalMatrix : public ShaderFunctionTest {};

const char* k_forms = R"(
vec3 inverse_form(mat3 m, vec3 n) { return normalize(transpose(inverse(m)) * n); }
vec3 float_cofactor_form(mat3 m, vec3 n) {
    mat3 c = mat3(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1]));
    return normalize(c * (dot(m[0], c[0]) < 0.0 ? -1.0 : 1.0) * n);
}
)";

GlslKernel kernel() {
    return {"normal_matrix", {"tamarin/normal_matrix.glsl"},
            "mat3 m = load_mat3(0);\n"
            "vec3 n = load3(9);\n"
            "store(0, inverse_form(m, n));\n"
            "store(3, float_cofactor_form(m, n));\n"
            "store(6, normalize(tam_normal_matrix(m) * n));\n"
            "store(9, tam_transform_normal(m, n));\n"
            "store(12, normalize(load_mat3(12) * n));\n",
            k_forms};
}

// The float matrix's exact cofactors: each is a·b − c·d of floats, whose products are exact in
// double, so one rounding (2^-53) is all. det's sign from long double.
glm::dmat3 exact_cofactors(const Input& in, double& det) {
    const glm::dvec3 a(in[0], in[1], in[2]), b(in[3], in[4], in[5]), c(in[6], in[7], in[8]);
    const glm::dmat3 cof(glm::cross(b, c), glm::cross(c, a), glm::cross(a, b));
    det = static_cast<double>(static_cast<long double>(a.x) * cof[0].x + static_cast<long double>(a.y) * cof[0].y +
                              static_cast<long double>(a.z) * cof[0].z);
    return cof;
}

struct Sample {
    Input in{};
    glm::dmat3 intended{1.0};  // the double matrix `in` was rounded from
    bool cancelling = false;   // a normal for which C·n cancels
};

constexpr int k_forms_count = 4;
const char* const k_form_names[k_forms_count] = {"inverse-transpose", "float cofactor", "tam_normal_matrix",
                                                 "tam_transform_normal"};

struct FormFigures {
    double max_angle = 0.0;             // random normals, finite results
    double max_angle_cancelling = 0.0;  // normals for which C·n cancels
    int nan_or_inf = 0;
    int flipped = 0;                    // more than 90° off: the normal points into the surface
};

struct Figures {
    FormFigures form[k_forms_count];
    double max_bound_used[k_forms_count] = {};  // the library forms' angle / their bound
    int over_bound[k_forms_count] = {};
    double float_matrix_vs_intended = 0.0;  // exact normals of the float matrix vs the intended ones
    double host_vs_intended = 0.0;          // host normal_matrix (double → float) vs intended
};

bool finite3(const Output& o, int k) {
    return is_finite(o[static_cast<std::size_t>(3 * k)]) && is_finite(o[static_cast<std::size_t>(3 * k + 1)]) &&
           is_finite(o[static_cast<std::size_t>(3 * k + 2)]);
}
glm::dvec3 get3(const Output& o, int k) {
    return {o[static_cast<std::size_t>(3 * k)], o[static_cast<std::size_t>(3 * k + 1)], o[static_cast<std::size_t>(3 * k + 2)]};
}

Figures measure(const std::vector<Sample>& samples, const std::vector<Output>& out) {
    Figures f;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const Input& in = samples[i].in;
        double det = 0.0;
        const glm::dmat3 c = exact_cofactors(in, det);
        const glm::dvec3 n(in[9], in[10], in[11]);
        const glm::dvec3 truth = c * n * (det < 0.0 ? -1.0 : 1.0);
        if (truth == glm::dvec3(0.0)) {  // n in the null space of a flat matrix: no normal left
            if (get3(out[i], 3) != glm::dvec3(0.0)) ++f.over_bound[3];  // documented: 0, not NaN
            continue;
        }
        // The float product C·n can be no better than its rounded entries allow: the error of
        // each component is a few ulp of Σ|c_ij·n_j|, so the angle is a few ulp times
        // A = ‖|C|·|n|‖ / ‖C·n‖ (about 1 for most normals, large when C·n cancels).
        const glm::dmat3 abs_c(glm::abs(c[0]), glm::abs(c[1]), glm::abs(c[2]));
        const double amplification = glm::length(abs_c * glm::abs(n)) / glm::length(c * n);
        // tam_normal_matrix: one rounding of each scaled entry (½ ulp), the float 3-term
        // products (3 ulp of the magnitudes), normalize() (2 ulp): (4A + 4) ulp of angle.
        // tam_transform_normal: the product in double (A·2^-53 at most 3 times), then one
        // rounding of a unit vector: 2 ulp of angle, whatever the normal. 2^-24 rad per ulp.
        double bound[k_forms_count] = {0.0, 0.0, (4.0 * amplification + 4.0) * 0x1p-24,
                                       2.0 * 0x1p-24 + 4.0 * amplification * 0x1p-53};
        for (int k = 0; k < k_forms_count; ++k) {
            FormFigures& ff = f.form[k];
            if (!finite3(out[i], k)) {
                ++ff.nan_or_inf;
                if (bound[k] > 0.0) ++f.over_bound[k];
                continue;
            }
            const double angle = angle_between(get3(out[i], k), truth);
            double& max_angle = samples[i].cancelling ? ff.max_angle_cancelling : ff.max_angle;
            max_angle = std::max(max_angle, angle);
            if (angle > 0.5 * std::numbers::pi) ++ff.flipped;
            if (bound[k] > 0.0) {
                f.max_bound_used[k] = std::max(f.max_bound_used[k], angle / bound[k]);
                if (!(angle <= bound[k])) ++f.over_bound[k];
            }
        }
        if (!samples[i].cancelling) {
            const glm::dvec3 intended = normal_matrix(glm::dmat4(samples[i].intended)) * n;
            f.float_matrix_vs_intended = std::max(f.float_matrix_vs_intended, angle_between(truth, intended));
            if (finite3(out[i], 4))
                f.host_vs_intended = std::max(f.host_vs_intended, angle_between(get3(out[i], 4), intended));
        }
    }
    return f;
}

void print(const char* what, const Figures& f, std::size_t n) {
    std::string line = std::string("normal matrix, ") + what + " (" + std::to_string(n) + " normals):";
    for (int k = 0; k < k_forms_count; ++k) {
        char text[200];
        std::snprintf(text, sizeof text, " %s %.2g rad (cancelling n %.2g), NaN %d, flipped %d", k_form_names[k],
                      f.form[k].max_angle, f.form[k].max_angle_cancelling, f.form[k].nan_or_inf, f.form[k].flipped);
        line += text;
        if (k >= 2) {
            std::snprintf(text, sizeof text, ", bound used %.2f", f.max_bound_used[k]);
            line += text;
        }
        line += k + 1 < k_forms_count ? ";" : "";
    }
    print_figure(line);
    char text[200];
    std::snprintf(text, sizeof text, "normal matrix, %s: float matrix vs intended %.2g rad, host double path %.2g rad", what,
                  f.float_matrix_vs_intended, f.host_vs_intended);
    print_figure(text);
}

glm::dmat3 random_rotation(std::mt19937& rng) {
    std::normal_distribution<double> g;
    const glm::dvec3 axis = glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
    std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
    return glm::dmat3(glm::rotate(glm::dmat4(1.0), angle(rng), axis));
}

// For each scale: the scale alone, and (unless `variants` is 1) between two random rotations
// (R1·S·R2, the general case, whose float columns are nearly parallel); random unit normals,
// and normals for which C·n cancels (perpendicular to the cofactor matrix's largest direction).
std::vector<Sample> inputs(const std::vector<glm::dvec3>& scales, unsigned seed, int variants) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> g;
    std::vector<Sample> samples;
    for (const glm::dvec3& s : scales)
        for (int variant = 0; variant < variants; ++variant) {
            const glm::dmat3 r1 = variant == 0 ? glm::dmat3(1.0) : random_rotation(rng);
            const glm::dmat3 r2 = variant == 0 ? glm::dmat3(1.0) : random_rotation(rng);
            Sample base;
            base.intended = r1 * glm::dmat3(s.x, 0, 0, 0, s.y, 0, 0, 0, s.z) * r2;
            const glm::dmat3 host = normal_matrix(glm::dmat4(base.intended));
            for (int c = 0; c < 3; ++c)
                for (int r = 0; r < 3; ++r) {
                    base.in[static_cast<std::size_t>(3 * c + r)] = static_cast<float>(base.intended[c][r]);
                    base.in[static_cast<std::size_t>(12 + 3 * c + r)] = static_cast<float>(host[c][r]);
                }
            // cof(R1·S·R2) = R1·cof(S)·R2, largest along R2's row for the smallest |scale|.
            const glm::dvec3 a = glm::abs(s);
            const int smallest = a.x <= a.y && a.x <= a.z ? 0 : (a.y <= a.z ? 1 : 2);
            const glm::dvec3 big_row = glm::transpose(r2)[smallest];
            for (int k = 0; k < 60; ++k) {
                Sample e = base;
                glm::dvec3 n = glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
                e.cancelling = k % 6 == 0;
                if (e.cancelling) n = glm::normalize(glm::cross(big_row, n));
                e.in[9] = static_cast<float>(n.x), e.in[10] = static_cast<float>(n.y), e.in[11] = static_cast<float>(n.z);
                samples.push_back(e);
            }
        }
    return samples;
}

Figures run_case(const char* what, const std::vector<glm::dvec3>& scales, unsigned seed, int variants = 9) {
    const auto samples = inputs(scales, seed, variants);
    std::vector<Input> in;
    for (const auto& s : samples) in.push_back(s.in);
    auto run = run_glsl<Output>(kernel(), in);
    EXPECT_TRUE(run.ok()) << run.failure;
    if (!run.ok()) return {};
    const Figures f = measure(samples, run.values);
    print(what, f, in.size());
    return f;
}

void expect_library_within_bounds(const Figures& f) {
    for (int k : {2, 3}) {
        EXPECT_EQ(f.form[k].nan_or_inf, 0) << k_form_names[k];
        EXPECT_EQ(f.form[k].flipped, 0) << k_form_names[k];
        EXPECT_EQ(f.over_bound[k], 0) << k_form_names[k];
    }
}

TEST_F(ShaderFunctionNormalMatrix, ModerateScaleAllFormsAgree) {
    // Uniform and mild non-uniform scale: every form is a few ulp, so the bound is not loose
    // for the library form and the comparison below means something.
    const Figures f = run_case("scale (0.5,1,2)", {{0.5, 1.0, 2.0}, {1.0, 1.0, 1.0}, {3.0, 3.0, 3.0}}, 1);
    expect_library_within_bounds(f);
    for (const auto& form : f.form) {
        EXPECT_EQ(form.nan_or_inf, 0);
        EXPECT_LE(std::max(form.max_angle, form.max_angle_cancelling), 1e-5);
    }
}

TEST_F(ShaderFunctionNormalMatrix, NonUniformScale1e4) {
    // det of R1·S·R2 computed in float is the difference of terms ~1e8 times larger than
    // itself: its sign is noise, so the inverse-transpose (and float cofactors with a float
    // det's sign) turn some normals inside out.
    const Figures f = run_case("scale (1e-4,1,1e4)", {{1e-4, 1.0, 1e4}, {1e4, 1e-4, 1.0}, {1e-4, 1e-4, 1.0}, {1e4, 1e4, 1.0}}, 2);
    expect_library_within_bounds(f);
    EXPECT_GT(f.form[0].flipped + f.form[0].nan_or_inf, 0);
}

TEST_F(ShaderFunctionNormalMatrix, NonUniformScale1e6) {
    // The same with terms 1e12 times larger than det. The float matrix itself no longer
    // says which side the intended transform's normals are on (see the second figure line):
    // only the host's double normal matrix does.
    const Figures f = run_case("scale (1e-6,1,1e6)", {{1e-6, 1.0, 1e6}, {1e6, 1.0, 1e-6}}, 3);
    expect_library_within_bounds(f);
    EXPECT_GT(f.form[0].flipped + f.form[0].nan_or_inf, 0);
}

TEST_F(ShaderFunctionNormalMatrix, UniformScaleOutsideFloatDeterminantRange) {
    // det = s³ overflows float above s ≈ 7e12 and flushes to 0 below ≈ 2e-13, cofactors s²
    // at 1.8e19 and 1e-19: the inverse-transpose is NaN there and the float cofactors at the
    // extremes; tam_normal_matrix works in double and scales its result to 1.
    const Figures f = run_case("uniform scale 1e-20 ... 1e20",
                               {{1e-15, 1e-15, 1e-15}, {1e15, 1e15, 1e15}, {1e-20, 1e-20, 1e-20}, {1e20, 1e20, 1e20}}, 4);
    expect_library_within_bounds(f);
    EXPECT_GT(f.form[0].nan_or_inf, 0);
}

TEST_F(ShaderFunctionNormalMatrix, MirroringKeepsNormalsOutward) {
    // det < 0: the cofactor matrix alone would turn every normal inside out.
    const Figures f = run_case("mirrored (-1e-4,1,1e4)", {{-1.0, 1.0, 1.0}, {-1e-4, 1.0, 1e4}, {1e-4, -1.0, -1e4}}, 5);
    expect_library_within_bounds(f);
}

TEST_F(ShaderFunctionNormalMatrix, FlatteningScaleKeepsTheFlatNormal) {
    // A scale of 0 flattens the mesh: det = 0, so inverse() has nothing to divide by, while the
    // cofactors still give the flat surface's normal (±the flattened axis). Axis-aligned only:
    // a rotated flat matrix has a float det of pure rounding noise, whose sign no form can know.
    const Figures f = run_case("flattened (0,1,1)", {{0.0, 1.0, 1.0}, {1.0, 0.0, 2.0}, {3.0, 1.0, 0.0}}, 6, 1);
    expect_library_within_bounds(f);
    EXPECT_GT(f.form[0].nan_or_inf, 0);
}

}  // namespace
}  // namespace tamarin::testing

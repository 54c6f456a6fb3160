// tam_safe_normalize (shaders/tamarin/normalize.glsl) against normalize() in double, with the
// degenerate normals a user's mesh can carry: zero, tiny (v·v underflows), huge (overflows).
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

#include "glsl_harness.h"

namespace tamarin::testing {
namespace {

using Input = std::array<float, 3>;
using Output = std::array<float, 3>;

class ShaderFunctionSafeNormalize : public ShaderFunctionTest {};

GlslKernel stable_kernel() {
    return {"safe_normalize", {"tamarin/normalize.glsl"},
            "store(0, tam_safe_normalize(load3(0), vec3(0.0, 0.0, 1.0)));\n"};
}
GlslKernel naive_kernel() { return {"naive_normalize", {}, "store(0, normalize(load3(0)));\n"}; }

// Scaling by the largest component is exact up to ½ ulp per component; dot() of values in
// [−1, 1] adds 3 roundings, inversesqrt 2 ulp (GLSL), the product ½ ulp: a few ulp of 1 in
// direction and length. 2^-21 is 8 ulp.
constexpr double k_bound = 0x1p-21;

TEST_F(ShaderFunctionSafeNormalize, DegenerateAndOrdinaryVectors) {
    std::mt19937 rng(7);
    std::normal_distribution<float> g;
    std::vector<Input> inputs;
    for (int i = 0; i < 2000; ++i) inputs.push_back({g(rng), g(rng), g(rng)});
    for (float scale : {1e-30f, 1e-20f, 1e-38f, 1e30f, 3e38f})
        for (int i = 0; i < 50; ++i) inputs.push_back({g(rng) * scale, g(rng) * scale, g(rng) * scale});
    const std::size_t zero_index = inputs.size();
    inputs.push_back({0.0f, 0.0f, 0.0f});
    inputs.push_back({-0.0f, 0.0f, -0.0f});

    auto stable = run_glsl<Output>(stable_kernel(), inputs);
    ASSERT_TRUE(stable.ok()) << stable.failure;
    auto naive = run_glsl<Output>(naive_kernel(), inputs);
    ASSERT_TRUE(naive.ok()) << naive.failure;

    double max_angle = 0.0, max_length = 0.0;
    int stable_bad = 0, naive_bad = 0;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        const Output& s = stable.values[i];
        const Output& n = naive.values[i];
        if (!is_finite(n[0]) || !is_finite(n[1]) || !is_finite(n[2]) ||
            std::fabs(std::sqrt(double(n[0]) * n[0] + double(n[1]) * n[1] + double(n[2]) * n[2]) - 1.0) > 1e-3)
            ++naive_bad;
        ASSERT_TRUE(is_finite(s[0]) && is_finite(s[1]) && is_finite(s[2])) << "element " << i;
        if (i >= zero_index) {
            EXPECT_EQ(s, (Output{0.0f, 0.0f, 1.0f})) << "a zero vector takes the fallback";
            continue;
        }
        const glm::dvec3 v(inputs[i][0], inputs[i][1], inputs[i][2]);
        if (glm::length(v) == 0.0) continue;  // flushed subnormals
        const glm::dvec3 out(s[0], s[1], s[2]);
        const double angle = angle_between(out, v);
        const double length = std::fabs(glm::length(out) - 1.0);
        max_angle = std::max(max_angle, angle);
        max_length = std::max(max_length, length);
        if (angle > k_bound || length > k_bound) ++stable_bad;
    }
    char line[256];
    std::snprintf(line, sizeof line,
                  "safe normalize: max angle %.2e rad, max |len-1| %.2e, 0 NaN; naive normalize(): %d of %zu "
                  "NaN/Inf or not unit (zero, tiny, huge)",
                  max_angle, max_length, naive_bad, inputs.size());
    print_figure(line);
    EXPECT_EQ(stable_bad, 0);
    EXPECT_GT(naive_bad, 0);  // the textbook form really fails on these inputs
}

}  // namespace
}  // namespace tamarin::testing

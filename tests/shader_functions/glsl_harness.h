// Runs GLSL functions from the shader library on the GL device, one compute-shader invocation
// per input element, so each can be compared with a double-precision reference on the host.
//
//   GlslKernel k("sphere_map", {"tamarin/sphere_map.glsl"},
//                 "store(0, tam_sphere_map_coords(load3(0)));");
//   auto run = run_glsl<std::array<float, 2>>(k, directions);  // directions: vector<array<float, 3>>
//   ASSERT_TRUE(run.ok()) << run.failure;
//
// Elements travel as plain float arrays (the SSBOs are `float[]`, std430), so a C++ element is
// any trivially copyable type made of floats (std::array<float, N>, a struct of floats) and
// std430's vec3 padding can never misalign the two sides. The body reads element k's floats
// with load1/load2/load3/load4/load_mat3(offset) (mat3: 9 floats, column-major) and writes with
// the overloaded store(offset, float|vec2|vec3|vec4). An output float the body does not write
// stays NaN, so a forgotten store fails the comparison instead of passing as zero.
#pragma once

#include <cstddef>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "core/diagnostic.h"
#include "platform/gl_backend.h"

#include <gtest/gtest.h>

namespace tamarin::testing {

struct GlslKernel {
    GlslKernel(std::string kernel_name, std::vector<std::string> library_files, std::string per_element,
               std::string file_scope = {})
        : name(std::move(kernel_name)), includes(std::move(library_files)),
          declarations(std::move(file_scope)), body(std::move(per_element)) {}

    std::string name;                   // the generated shader is "<name>.comp" in diagnostics
    std::vector<std::string> includes;  // library files, resolved like any shader's #include
    std::string declarations;           // file-scope GLSL after the includes (helpers, uniforms)
    std::string body;                   // per-element code; tam_index is the element's index
    std::vector<std::filesystem::path> include_dirs;  // searched before the shader library
};

struct GlslFloats {
    std::vector<float> values;
    Diagnostics diagnostics;  // compile/link problems, mapped to files and lines
    std::string failure;      // empty on success; else the diagnostics and a numbered listing
    bool ok() const { return failure.empty(); }
};

// The untyped core: `count` elements of `in_floats` floats each, `out_floats` per result.
// Needs a current GL 4.3+ context.
GlslFloats run_glsl_floats(const GlslKernel& kernel, const float* inputs, std::size_t count,
                           std::size_t in_floats, std::size_t out_floats);

// The program text run_glsl compiles (before #include resolution), for listings and tests.
std::string kernel_text(const GlslKernel& kernel, std::size_t in_floats, std::size_t out_floats);

template <class Out>
struct GlslRun {
    std::vector<Out> values;
    Diagnostics diagnostics;
    std::string failure;
    bool ok() const { return failure.empty(); }
};

template <class Out, class In>
GlslRun<Out> run_glsl(const GlslKernel& kernel, const std::vector<In>& inputs) {
    static_assert(std::is_trivially_copyable_v<In> && sizeof(In) % sizeof(float) == 0);
    static_assert(std::is_trivially_copyable_v<Out> && sizeof(Out) % sizeof(float) == 0);
    static_assert(std::is_default_constructible_v<Out>);
    GlslFloats raw = run_glsl_floats(kernel, reinterpret_cast<const float*>(inputs.data()),
                                     inputs.size(), sizeof(In) / sizeof(float),
                                     sizeof(Out) / sizeof(float));
    GlslRun<Out> run{{}, std::move(raw.diagnostics), std::move(raw.failure)};
    if (!run.ok()) return run;
    run.values.resize(inputs.size());
    if (!run.values.empty()) std::memcpy(run.values.data(), raw.values.data(), raw.values.size() * sizeof(float));
    return run;
}

// Every ShaderFunction* fixture: one headless core-profile 4.5 context per suite.
class ShaderFunctionTest : public ::testing::Test {
protected:
    static void SetUpTestSuite();
    static void TearDownTestSuite();
    void SetUp() override;

private:
    static std::unique_ptr<GlBackend> s_backend;
};

// ---- Measuring error ------------------------------------------------------------------------

// The spacing of floats at |x| (2^-149 for subnormals and zero): the unit of "ulp" bounds.
double float_ulp(double x);
// |got − reference| in units of float_ulp(reference); infinite for NaN or Inf.
double ulp_error(float got, double reference);
// The angle between two vectors in radians, accurate for tiny angles (atan2 of |a×b| and a·b).
double angle_between(const glm::dvec3& a, const glm::dvec3& b);
bool is_finite(float x);

// "[ figure   ] text": the one-line figures the lead quotes; kept on stdout, one per case.
void print_figure(const std::string& text);

}  // namespace tamarin::testing

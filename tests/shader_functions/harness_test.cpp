// The harness itself: every element comes back, a store the body forgets reads as NaN, and
// compile errors surface with the file and line they are in, library includes included.
#include <algorithm>
#include <array>
#include <cmath>

#include "glsl_harness.h"
#include "temp_folder.h"

namespace tamarin::testing {
namespace {

class ShaderFunctionHarness : public ShaderFunctionTest {};

// The 1-based line of the first occurrence of `needle` in `text`; 0 when absent.
int line_of(const std::string& text, const std::string& needle) {
    const std::size_t at = text.find(needle);
    if (at == std::string::npos) return 0;
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

TEST_F(ShaderFunctionHarness, EveryElementComesBackInOrder) {
    // 1000 + 37: not a multiple of the work-group size, so the last group is partly idle.
    std::vector<std::array<float, 3>> in(1037);
    for (std::size_t i = 0; i < in.size(); ++i)
        in[i] = {static_cast<float>(i), 0.5f * static_cast<float>(i), -1.0f};
    const GlslKernel k("identity", {}, "vec3 v = load3(0);\n"
                                        "store(0, vec2(v.x + v.y, v.z * float(tam_index)));\n");
    auto run = run_glsl<std::array<float, 2>>(k, in);
    ASSERT_TRUE(run.ok()) << run.failure;
    ASSERT_EQ(run.values.size(), in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
        ASSERT_EQ(run.values[i][0], 1.5f * static_cast<float>(i)) << i;  // exact: small integers and halves
        ASSERT_EQ(run.values[i][1], -static_cast<float>(i)) << i;
    }
}

TEST_F(ShaderFunctionHarness, AnOutputTheBodyDoesNotWriteIsNaN) {
    std::vector<std::array<float, 1>> in(70, {1.0f});
    const GlslKernel k("half_written", {}, "store(0, load1(0));\n");
    auto run = run_glsl<std::array<float, 2>>(k, in);
    ASSERT_TRUE(run.ok()) << run.failure;
    for (const auto& v : run.values) {
        EXPECT_EQ(v[0], 1.0f);
        EXPECT_TRUE(std::isnan(v[1]));
    }
}

TEST_F(ShaderFunctionHarness, CompileErrorNamesTheKernelLine) {
    const GlslKernel k("broken", {}, "float x = load1(0);\nstore(0, x + undefined_thing);\n");
    auto run = run_glsl<std::array<float, 1>>(k, std::vector<std::array<float, 1>>(4));
    ASSERT_FALSE(run.ok());
    const int line = line_of(kernel_text(k, 1, 1), "undefined_thing");
    ASSERT_GT(line, 0);
    bool found = false;
    for (const auto& d : run.diagnostics)
        found = found || (d.severity == Severity::error && d.file == "broken.comp" && d.line == line);
    EXPECT_TRUE(found) << run.failure;
    EXPECT_NE(run.failure.find("broken.comp:" + std::to_string(line)), std::string::npos) << run.failure;
    EXPECT_NE(run.failure.find("undefined_thing"), std::string::npos);  // the listing is shown
}

TEST_F(ShaderFunctionHarness, ErrorInAnIncludedFilePointsIntoIt) {
    const TempFolder dir("tamarin_glsl_harness_");
    dir.write("helper.glsl", "// helper\nfloat helper(float x) {\n    return x * oops;\n}\n");
    GlslKernel k("uses_helper", {"helper.glsl", "tamarin/phong.glsl"}, "store(0, helper(load1(0)));\n");
    k.include_dirs = {dir.path()};
    auto run = run_glsl<std::array<float, 1>>(k, std::vector<std::array<float, 1>>(4));
    ASSERT_FALSE(run.ok());
    bool found = false;
    for (const auto& d : run.diagnostics)
        found = found || (d.severity == Severity::error && d.file.ends_with("helper.glsl") && d.line == 3);
    EXPECT_TRUE(found) << run.failure;
}

TEST_F(ShaderFunctionHarness, MissingLibraryFileIsAnError) {
    const GlslKernel k("missing", {"tamarin/no_such_file.glsl"}, "store(0, 1.0);\n");
    auto run = run_glsl<std::array<float, 1>>(k, std::vector<std::array<float, 1>>(1));
    ASSERT_FALSE(run.ok());
    EXPECT_NE(run.failure.find("cannot find include 'tamarin/no_such_file.glsl'"), std::string::npos)
        << run.failure;
}

}  // namespace
}  // namespace tamarin::testing

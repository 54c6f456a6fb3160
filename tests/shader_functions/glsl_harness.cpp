#include "glsl_harness.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "gl/gl_handle.h"
#include "gl/program_builder.h"
#include "plan/shader_source.h"

namespace tamarin::testing {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t k_local_size = 64;

std::string numbered(const std::string& text) {
    std::ostringstream out;
    std::istringstream lines(text);
    std::string line;
    for (int n = 1; std::getline(lines, line); ++n) {
        char prefix[16];
        std::snprintf(prefix, sizeof prefix, "%4d | ", n);
        out << prefix << line << '\n';
    }
    return out.str();
}

GlslFloats failed(GlslFloats result, const std::string& why, const std::string& listing) {
    std::string text;
    for (const auto& d : result.diagnostics) text += format_diagnostic(d) + "\n";
    if (!why.empty()) text += why + "\n";
    text += "generated kernel:\n" + numbered(listing);
    result.failure = std::move(text);
    return result;
}

}  // namespace

std::string kernel_text(const GlslKernel& kernel, std::size_t in_floats, std::size_t out_floats) {
    std::string t = "#version 450 core\n";
    t += "layout(local_size_x = " + std::to_string(k_local_size) + ") in;\n";
    for (const auto& include : kernel.includes) t += "#include \"" + include + "\"\n";
    t += "layout(std430, binding = 0) readonly buffer TamInputs { float tam_inputs[]; };\n"
         "layout(std430, binding = 1) writeonly buffer TamOutputs { float tam_outputs[]; };\n"
         "uniform uint tam_count;\n"
         "uniform uint tam_base;\n"
         "uint tam_index;\n";
    t += "const uint TAM_IN_FLOATS = " + std::to_string(in_floats) + "u;\n";
    t += "const uint TAM_OUT_FLOATS = " + std::to_string(out_floats) + "u;\n";
    t += "float load1(uint k) { return tam_inputs[tam_index * TAM_IN_FLOATS + k]; }\n"
         "vec2 load2(uint k) { return vec2(load1(k), load1(k + 1u)); }\n"
         "vec3 load3(uint k) { return vec3(load1(k), load1(k + 1u), load1(k + 2u)); }\n"
         "vec4 load4(uint k) { return vec4(load3(k), load1(k + 3u)); }\n"
         "mat3 load_mat3(uint k) { return mat3(load3(k), load3(k + 3u), load3(k + 6u)); }\n"
         "void store(uint k, float v) { tam_outputs[tam_index * TAM_OUT_FLOATS + k] = v; }\n"
         "void store(uint k, vec2 v) { store(k, v.x); store(k + 1u, v.y); }\n"
         "void store(uint k, vec3 v) { store(k, v.xy); store(k + 2u, v.z); }\n"
         "void store(uint k, vec4 v) { store(k, v.xyz); store(k + 3u, v.w); }\n";
    t += kernel.declarations;
    if (!kernel.declarations.empty() && kernel.declarations.back() != '\n') t += '\n';
    t += "void main() {\n"
         "    tam_index = tam_base + gl_GlobalInvocationID.x;\n"
         "    if (tam_index >= tam_count) return;\n";
    t += kernel.body;
    if (!kernel.body.empty() && kernel.body.back() != '\n') t += '\n';
    t += "}\n";
    return t;
}

GlslFloats run_glsl_floats(const GlslKernel& kernel, const float* inputs, std::size_t count,
                           std::size_t in_floats, std::size_t out_floats) {
    GlslFloats result;
    const std::string text = kernel_text(kernel, in_floats, out_floats);
    std::vector<fs::path> dirs = kernel.include_dirs;
    dirs.push_back(fs::path(TAMARIN_SOURCE_DIR) / "shaders");
    auto source = gl::preprocess_shader_text(text, kernel.name + ".comp",
                                             fs::path(TAMARIN_SOURCE_DIR) / "shaders", dirs);
    if (!source) {
        result.diagnostics.add(source.error());
        return failed(std::move(result), "", text);
    }
    auto build = gl::build_program({{GL_COMPUTE_SHADER, *source}});
    result.diagnostics = build.diagnostics;
    if (!build.ok()) return failed(std::move(result), "", text);
    if (count == 0) return result;

    // The output starts as NaN everywhere, so an element the body never writes cannot pass.
    std::vector<float> initial(count * out_floats, std::numeric_limits<float>::quiet_NaN());
    gl::Buffer in = gl::Buffer::create();
    gl::Buffer out = gl::Buffer::create();
    // A zero-float input element still needs a non-empty buffer to bind.
    const std::size_t in_bytes = std::max<std::size_t>(count * in_floats * sizeof(float), sizeof(float));
    glNamedBufferData(in.name(), static_cast<GLsizeiptr>(in_bytes), nullptr, GL_STATIC_DRAW);
    if (in_floats > 0)
        glNamedBufferSubData(in.name(), 0, static_cast<GLsizeiptr>(count * in_floats * sizeof(float)), inputs);
    glNamedBufferData(out.name(), static_cast<GLsizeiptr>(initial.size() * sizeof(float)),
                      initial.data(), GL_STATIC_READ);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, in.name());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, out.name());
    const GLuint program = build.program.name();
    glUseProgram(program);
    glProgramUniform1ui(program, glGetUniformLocation(program, "tam_count"), static_cast<GLuint>(count));

    GLint max_groups = 0;
    glGetIntegeri_v(GL_MAX_COMPUTE_WORK_GROUP_COUNT, 0, &max_groups);
    const std::size_t per_dispatch = static_cast<std::size_t>(std::max(max_groups, 1)) * k_local_size;
    for (std::size_t base = 0; base < count; base += per_dispatch) {
        const std::size_t n = std::min(per_dispatch, count - base);
        glProgramUniform1ui(program, glGetUniformLocation(program, "tam_base"), static_cast<GLuint>(base));
        glDispatchCompute(static_cast<GLuint>((n + k_local_size - 1) / k_local_size), 1, 1);
    }
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    result.values.resize(initial.size());
    glGetNamedBufferSubData(out.name(), 0, static_cast<GLsizeiptr>(result.values.size() * sizeof(float)),
                            result.values.data());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, 0);
    glUseProgram(0);
    if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
        char why[64];
        std::snprintf(why, sizeof why, "GL error 0x%04x while running the kernel", error);
        result.values.clear();
        return failed(std::move(result), why, text);
    }
    return result;
}

std::unique_ptr<GlBackend> ShaderFunctionTest::s_backend;

void ShaderFunctionTest::SetUpTestSuite() {
    GlContextRequest request;  // core 4.5: compute shaders, SSBOs, DSA
    auto backend = create_headless_backend(request);
    if (!backend) {
        std::fprintf(stderr, "%s\n", format_diagnostic(backend.error()).c_str());
        return;
    }
    s_backend = std::move(backend).value();
}

void ShaderFunctionTest::TearDownTestSuite() { s_backend.reset(); }

void ShaderFunctionTest::SetUp() {
    ASSERT_NE(s_backend, nullptr) << "no headless GL 4.5 context (see stderr)";
    s_backend->make_current();
}

double float_ulp(double x) {
    x = std::fabs(x);
    const double min_normal = static_cast<double>(std::numeric_limits<float>::min());
    if (!(x >= min_normal)) return std::ldexp(1.0, -149);
    int exponent = 0;
    std::frexp(x, &exponent);  // x = f · 2^exponent, f in [0.5, 1)
    return std::ldexp(1.0, exponent - 24);
}

double ulp_error(float got, double reference) {
    if (!std::isfinite(got)) return std::numeric_limits<double>::infinity();
    return std::fabs(static_cast<double>(got) - reference) / float_ulp(reference);
}

double angle_between(const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

bool is_finite(float x) { return std::isfinite(x); }

void print_figure(const std::string& text) {
    std::printf("[ figure   ] %s\n", text.c_str());
    std::fflush(stdout);
}

}  // namespace tamarin::testing

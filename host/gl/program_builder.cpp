#include "gl/program_builder.h"

#include "gl/info_log.h"

namespace tamarin::gl {
namespace {

std::string shader_log(GLuint shader) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 0), '\0');
    if (length > 0) glGetShaderInfoLog(shader, length, nullptr, log.data());
    while (!log.empty() && log.back() == '\0') log.pop_back();
    return log;
}

std::string program_log(GLuint program) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 0), '\0');
    if (length > 0) glGetProgramInfoLog(program, length, nullptr, log.data());
    while (!log.empty() && log.back() == '\0') log.pop_back();
    return log;
}

}  // namespace

const char* stage_name(GLenum stage) {
    switch (stage) {
        case GL_VERTEX_SHADER: return "vertex";
        case GL_FRAGMENT_SHADER: return "fragment";
        case GL_GEOMETRY_SHADER: return "geometry";
        case GL_COMPUTE_SHADER: return "compute";
        case GL_TESS_CONTROL_SHADER: return "tessellation control";
        case GL_TESS_EVALUATION_SHADER: return "tessellation evaluation";
        default: return "unknown";
    }
}

ProgramBuild build_program(const std::vector<ShaderStage>& stages) {
    ProgramBuild build;
    std::vector<Shader> shaders;
    bool compiled = true;
    for (const auto& stage : stages) {
        Shader shader = Shader::wrap(glCreateShader(stage.stage));
        const char* text = stage.source.text.c_str();
        glShaderSource(shader.name(), 1, &text, nullptr);
        glCompileShader(shader.name());
        GLint status = GL_FALSE;
        glGetShaderiv(shader.name(), GL_COMPILE_STATUS, &status);
        const std::string fallback = stage.source.files.empty() ? "" : stage.source.files[0];
        Diagnostics diagnostics;
        for (Diagnostic d : parse_info_log(shader_log(shader.name()), stage.source.files, fallback)) {
            locate_source_line(stage.source, d.file, d.line);
            diagnostics.add(std::move(d));
        }
        if (status != GL_TRUE && !diagnostics.has_errors())
            diagnostics.add(Diagnostic::error(fallback, 0, 0,
                                              std::string(stage_name(stage.stage)) +
                                                  " shader failed to compile (empty log)"));
        build.diagnostics.append(diagnostics);
        compiled = compiled && status == GL_TRUE;
        shaders.push_back(std::move(shader));
    }
    if (!compiled) return build;

    Program program = Program::create();
    for (const auto& shader : shaders) glAttachShader(program.name(), shader.name());
    glLinkProgram(program.name());
    for (const auto& shader : shaders) glDetachShader(program.name(), shader.name());
    GLint linked = GL_FALSE;
    glGetProgramiv(program.name(), GL_LINK_STATUS, &linked);
    const std::string fallback =
        stages.empty() || stages.back().source.files.empty() ? "" : stages.back().source.files[0];
    auto diagnostics = parse_info_log(program_log(program.name()), {}, fallback);
    if (linked != GL_TRUE) {
        if (!diagnostics.has_errors())
            diagnostics.add(Diagnostic::error(fallback, 0, 0, "program failed to link"));
        build.diagnostics.append(diagnostics);
        return build;
    }
    // A linked program's log holds warnings at most; Mesa prints none for clean programs.
    for (auto d : diagnostics) {
        if (d.severity == Severity::error) d.severity = Severity::warning;
        build.diagnostics.add(d);
    }
    build.program = std::move(program);
    return build;
}

}  // namespace tamarin::gl

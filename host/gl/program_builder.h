// Compiles and links a program. A failure is data: the diagnostics say where, and the caller
// keeps whatever program it had before.
#pragma once

#include <string>
#include <vector>

#include "gl/gl_handle.h"
#include "plan/shader_source.h"

namespace tamarin::gl {

struct ShaderStage {
    GLenum stage = GL_VERTEX_SHADER;  // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, GL_COMPUTE_SHADER…
    ShaderSource source;
};

struct ProgramBuild {
    Program program;          // empty when compile or link failed
    Diagnostics diagnostics;  // errors and warnings, mapped to files and lines
    bool ok() const { return static_cast<bool>(program); }
};

ProgramBuild build_program(const std::vector<ShaderStage>& stages);

const char* stage_name(GLenum stage);

}  // namespace tamarin::gl

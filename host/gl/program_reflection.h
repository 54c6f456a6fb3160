// What a linked program actually uses, read with the program-interface queries. The renderer
// supplies exactly these inputs, uniforms and samplers and nothing else.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <epoxy/gl.h>

namespace tamarin::gl {

// A program resource's name (glGetProgramResourceName); `length` is its GL_NAME_LENGTH, asked
// for when not given. Every reflection here and in render/ reads names through this.
std::string resource_name(GLuint program, GLenum interface, GLuint index, GLint length = -1);

struct ActiveInput {
    std::string name;   // "a_position", or a built-in such as "gl_Vertex"
    GLenum type = 0;
    GLint location = -1;  // -1 for built-ins
    bool is_builtin() const { return name.rfind("gl_", 0) == 0; }
};

struct ActiveUniform {
    std::string name;   // array suffix "[0]" removed
    GLenum type = 0;
    GLint array_size = 1;
    GLint location = -1;  // -1 for built-in state (gl_ModelViewMatrix …)
    bool is_array = false;     // declared as an array (GL names it "a[0]"), even of one active element
    bool in_vertex = false;    // referenced by the vertex stage (messages name that file)
    bool in_fragment = false;
    bool in_geometry = false;
    bool in_tess_control = false;
    bool in_tess_evaluation = false;
    bool is_builtin() const { return name.rfind("gl_", 0) == 0; }
};

struct ProgramReflection {
    std::vector<ActiveInput> inputs;
    std::vector<ActiveUniform> uniforms;  // default uniform block only
    const ActiveUniform* find_uniform(const std::string& name) const;
    bool uses_builtin(const std::string& prefix) const;  // any input or uniform starting so
    // Reads fixed-function state the host loads (gl_ModelViewMatrix, gl_TextureMatrix,
    // gl_LightSource …); gl_VertexID, gl_InstanceID, gl_DepthRange are not that state.
    bool reads_legacy_state() const;
};

ProgramReflection reflect_program(GLuint program);

bool is_sampler_type(GLenum type);
bool is_cube_sampler_type(GLenum type);
// The texture target a sampler type reads (GL_TEXTURE_2D for sampler2D, sampler2DShadow and
// isampler2D …); 0 for a type that is not a sampler.
GLenum sampler_target(GLenum type);
bool is_integer_sampler_type(GLenum type);  // isampler*, usampler*
// "vec3", "mat4", "sampler2D" …; "unknown" otherwise.
const char* glsl_type_name(GLenum type);

}  // namespace tamarin::gl

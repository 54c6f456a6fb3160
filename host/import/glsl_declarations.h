// The uniforms and vertex inputs a GLSL source declares, found by a small tokenizer (comments
// and preprocessor lines skipped), without a GL context: the importer needs them to carry over
// only the values a pass's shaders read, with the component count the shader declares.
#pragma once

#include <string>
#include <vector>

namespace tamarin::import {

struct GlslDeclaration {
    std::string type;         // "vec3", "sampler2D", "mat4" …
    std::string name;
    int array_length = 0;     // 0: not an array; -1: an array whose length is not a literal
    int line = 0;             // 1-based, in the source given
};

struct GlslDeclarations {
    std::vector<GlslDeclaration> uniforms;
    std::vector<GlslDeclaration> inputs;   // `attribute` (GLSL 1.10) and `in` in a vertex shader
    int version = 0;                       // #version, 0 when absent (GLSL 1.10)
};

GlslDeclarations scan_glsl_declarations(const std::string& source, bool vertex_stage);

// The line (1-based) of the first integer literal that is an operand of arithmetic or a
// comparison ("5 * PI", "d > 0", "x / 2"), 0 if none. GLSL 1.10 converts no int to a float, so
// with a float operand these are errors to a strict compiler; 1.20 converts them. Int-with-int
// uses ("i < 4") are counted too: this says where 1.20 may be needed, not that it is.
int first_int_literal_in_arithmetic(const std::string& source);

// Components of a GLSL value type ("vec3" -> 3, "mat4" -> 16, "float" -> 1); 0 for samplers
// and anything else.
int glsl_component_count(const std::string& type);
bool is_glsl_sampler(const std::string& type);

}  // namespace tamarin::import

// The uniforms and vertex inputs of GLSL as legacy effects write it, found without a GL context.
#include <gtest/gtest.h>

#include "import/glsl_declarations.h"

using namespace tamarin::import;

TEST(GlslDeclarations, FindsUniformsWithTypesArraysAndLinesSkippingCommentsAndFunctions) {
    auto found = scan_glsl_declarations(R"(#version 120
// uniform float commented;
uniform vec3 lightDir;   /* uniform vec4 also_commented; */
uniform float Ka, Kd = 0.5, Ks;
uniform vec2 Offset[9];
uniform lowp sampler2D base;
uniform Block { vec4 inside; };
attribute vec4 rm_Vertex;
vec3 shade(in vec3 n) { uniform_like(n); return n; }
void main() { float uniform_local = 1.0; }
)", true);
    ASSERT_EQ(found.version, 120);
    ASSERT_EQ(found.uniforms.size(), 6u);
    EXPECT_EQ(found.uniforms[0].name, "lightDir");
    EXPECT_EQ(found.uniforms[0].type, "vec3");
    EXPECT_EQ(found.uniforms[0].line, 3);
    EXPECT_EQ(found.uniforms[2].name, "Kd");
    EXPECT_EQ(found.uniforms[3].name, "Ks");
    EXPECT_EQ(found.uniforms[4].array_length, 9);
    EXPECT_EQ(found.uniforms[5].type, "sampler2D");
    ASSERT_EQ(found.inputs.size(), 1u);
    EXPECT_EQ(found.inputs[0].name, "rm_Vertex");
    EXPECT_EQ(glsl_component_count("mat3x4"), 12);
    EXPECT_TRUE(is_glsl_sampler("samplerCube"));
}

TEST(GlslDeclarations, InOnlyCountsAsAVertexInputInTheVertexStage) {
    auto fragment = scan_glsl_declarations("in vec3 normal;\nuniform float k;\n", false);
    EXPECT_TRUE(fragment.inputs.empty());
    EXPECT_EQ(fragment.uniforms.size(), 1u);
    EXPECT_EQ(fragment.version, 0);
}

// Where GLSL 1.10 would refuse RenderMonkey-era code: an int literal as an operand.
TEST(GlslDeclarations, IntLiteralsInArithmeticAreFoundAndFloatsSignsAndIndicesAreNot) {
    EXPECT_EQ(first_int_literal_in_arithmetic("const float PI = 3.14159;\nfloat a = 5 * PI;\n"), 2);
    EXPECT_EQ(first_int_literal_in_arithmetic("float f(float x) {\n  // 2 * x in a comment\n  return x / 2;\n}\n"), 3);
    EXPECT_EQ(first_int_literal_in_arithmetic("bool b = d >= 0;"), 1);
    EXPECT_EQ(first_int_literal_in_arithmetic("float y = x + 1;"), 1);
    EXPECT_EQ(first_int_literal_in_arithmetic(
                  "float a = 5.0 * PI + .5 - 1e3;\nvec4 c = vec4(1, 0, 0, 1);\nfloat t = gl_TexCoord[0].s;\n"
                  "float n = -1.0; int k = -2; i++; float z = (-3.0);\n"),
              0);
}

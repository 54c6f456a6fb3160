// What each tam_uniform_type is made of, in one table: its GLSL name, the scalar it holds and its
// columns × rows. Everything that needs a type's shape (validation, counts, upload, listings)
// reads it here, so a new type is one line.
#pragma once

#include <cstddef>
#include <iterator>
#include <optional>
#include <string_view>

#include "tamarin/plugin.h"

namespace tamarin {

// How a component reaches the shader: through glUniform*f, *d, *i or *ui. Values are carried as
// doubles up to that call, which hold every float, int32, uint32 and bool exactly.
enum class ScalarKind { float32, float64, int32, uint32, boolean };

struct UniformTypeInfo {
    tam_uniform_type type;
    const char* name;   // as GLSL spells it
    ScalarKind scalar;
    unsigned columns;   // 1 for scalars and vectors
    unsigned rows;      // components of a vector, rows of a matrix
    unsigned components() const { return columns * rows; }
    bool is_matrix() const { return columns > 1; }
};

//        tam type           GLSL      scalar                 cols rows
#define TAM_UNIFORM_TYPE_TABLE(X)                                   \
    X(TAM_TYPE_FLOAT,    "float",   ScalarKind::float32, 1, 1)      \
    X(TAM_TYPE_VEC2,     "vec2",    ScalarKind::float32, 1, 2)      \
    X(TAM_TYPE_VEC3,     "vec3",    ScalarKind::float32, 1, 3)      \
    X(TAM_TYPE_VEC4,     "vec4",    ScalarKind::float32, 1, 4)      \
    X(TAM_TYPE_INT,      "int",     ScalarKind::int32,   1, 1)      \
    X(TAM_TYPE_IVEC2,    "ivec2",   ScalarKind::int32,   1, 2)      \
    X(TAM_TYPE_IVEC3,    "ivec3",   ScalarKind::int32,   1, 3)      \
    X(TAM_TYPE_IVEC4,    "ivec4",   ScalarKind::int32,   1, 4)      \
    X(TAM_TYPE_MAT3,     "mat3",    ScalarKind::float32, 3, 3)      \
    X(TAM_TYPE_MAT4,     "mat4",    ScalarKind::float32, 4, 4)      \
    X(TAM_TYPE_BOOL,     "bool",    ScalarKind::boolean, 1, 1)      \
    X(TAM_TYPE_BVEC2,    "bvec2",   ScalarKind::boolean, 1, 2)      \
    X(TAM_TYPE_BVEC3,    "bvec3",   ScalarKind::boolean, 1, 3)      \
    X(TAM_TYPE_BVEC4,    "bvec4",   ScalarKind::boolean, 1, 4)      \
    X(TAM_TYPE_UINT,     "uint",    ScalarKind::uint32,  1, 1)      \
    X(TAM_TYPE_UVEC2,    "uvec2",   ScalarKind::uint32,  1, 2)      \
    X(TAM_TYPE_UVEC3,    "uvec3",   ScalarKind::uint32,  1, 3)      \
    X(TAM_TYPE_UVEC4,    "uvec4",   ScalarKind::uint32,  1, 4)      \
    X(TAM_TYPE_DOUBLE,   "double",  ScalarKind::float64, 1, 1)      \
    X(TAM_TYPE_DVEC2,    "dvec2",   ScalarKind::float64, 1, 2)      \
    X(TAM_TYPE_DVEC3,    "dvec3",   ScalarKind::float64, 1, 3)      \
    X(TAM_TYPE_DVEC4,    "dvec4",   ScalarKind::float64, 1, 4)      \
    X(TAM_TYPE_MAT2,     "mat2",    ScalarKind::float32, 2, 2)      \
    X(TAM_TYPE_MAT2X3,   "mat2x3",  ScalarKind::float32, 2, 3)      \
    X(TAM_TYPE_MAT2X4,   "mat2x4",  ScalarKind::float32, 2, 4)      \
    X(TAM_TYPE_MAT3X2,   "mat3x2",  ScalarKind::float32, 3, 2)      \
    X(TAM_TYPE_MAT3X4,   "mat3x4",  ScalarKind::float32, 3, 4)      \
    X(TAM_TYPE_MAT4X2,   "mat4x2",  ScalarKind::float32, 4, 2)      \
    X(TAM_TYPE_MAT4X3,   "mat4x3",  ScalarKind::float32, 4, 3)      \
    X(TAM_TYPE_DMAT2,    "dmat2",   ScalarKind::float64, 2, 2)      \
    X(TAM_TYPE_DMAT3,    "dmat3",   ScalarKind::float64, 3, 3)      \
    X(TAM_TYPE_DMAT4,    "dmat4",   ScalarKind::float64, 4, 4)      \
    X(TAM_TYPE_DMAT2X3,  "dmat2x3", ScalarKind::float64, 2, 3)      \
    X(TAM_TYPE_DMAT2X4,  "dmat2x4", ScalarKind::float64, 2, 4)      \
    X(TAM_TYPE_DMAT3X2,  "dmat3x2", ScalarKind::float64, 3, 2)      \
    X(TAM_TYPE_DMAT3X4,  "dmat3x4", ScalarKind::float64, 3, 4)      \
    X(TAM_TYPE_DMAT4X2,  "dmat4x2", ScalarKind::float64, 4, 2)      \
    X(TAM_TYPE_DMAT4X3,  "dmat4x3", ScalarKind::float64, 4, 3)

inline constexpr UniformTypeInfo k_uniform_types[] = {
#define TAM_TYPE_ROW_(type, name, scalar, columns, rows) {type, name, scalar, columns, rows},
    TAM_UNIFORM_TYPE_TABLE(TAM_TYPE_ROW_)
#undef TAM_TYPE_ROW_
};
static_assert(std::size(k_uniform_types) == TAM_TYPE_COUNT_ - 1, "one row per tam_uniform_type");

// Null for TAM_TYPE_INVALID and anything outside the enum.
inline const UniformTypeInfo* uniform_type_info(tam_uniform_type type) {
    for (const auto& info : k_uniform_types)
        if (info.type == type) return &info;
    return nullptr;
}

inline std::optional<tam_uniform_type> uniform_type_from_name(std::string_view name) {
    for (const auto& info : k_uniform_types)
        if (name == info.name) return info.type;
    return std::nullopt;
}

inline bool is_integer_scalar(ScalarKind kind) {
    return kind == ScalarKind::int32 || kind == ScalarKind::uint32 || kind == ScalarKind::boolean;
}

}  // namespace tamarin

// The GL state a pass names, one row per value: {tam enum, manifest spelling, GL enum}. The
// manifest reader spells a value by its name, the importer maps a RenderMonkey/Shader Designer
// GL number to that name, and the renderer maps the tam enum to GL: three users of one table.
// The GL enums are plain numbers so that core/ needs no GL header; the renderer checks each
// against GL's own constant of the row's GL name (static_assert in render/).
//
// Each list is in tam enum order (row k holds value k), so a lookup by tam value is an index.
// Row 0 is "default": never spelt in a manifest, and its GL value is what the renderer uses
// for it (GL's own default for that state).
#pragma once

#include <cstddef>
#include <cstdint>
#include <iterator>

#include "tamarin/plugin.h"

// X(tam enum, manifest name, GL enum, GL name without GL_)
#define TAMARIN_BLEND_FACTORS(X)                                                                       \
    X(TAM_FACTOR_DEFAULT, "default", 0x0001, ONE)                                                      \
    X(TAM_FACTOR_ZERO, "zero", 0x0000, ZERO)                                                           \
    X(TAM_FACTOR_ONE, "one", 0x0001, ONE)                                                              \
    X(TAM_FACTOR_SRC_COLOR, "src_color", 0x0300, SRC_COLOR)                                            \
    X(TAM_FACTOR_ONE_MINUS_SRC_COLOR, "one_minus_src_color", 0x0301, ONE_MINUS_SRC_COLOR)              \
    X(TAM_FACTOR_DST_COLOR, "dst_color", 0x0306, DST_COLOR)                                            \
    X(TAM_FACTOR_ONE_MINUS_DST_COLOR, "one_minus_dst_color", 0x0307, ONE_MINUS_DST_COLOR)              \
    X(TAM_FACTOR_SRC_ALPHA, "src_alpha", 0x0302, SRC_ALPHA)                                            \
    X(TAM_FACTOR_ONE_MINUS_SRC_ALPHA, "one_minus_src_alpha", 0x0303, ONE_MINUS_SRC_ALPHA)              \
    X(TAM_FACTOR_DST_ALPHA, "dst_alpha", 0x0304, DST_ALPHA)                                            \
    X(TAM_FACTOR_ONE_MINUS_DST_ALPHA, "one_minus_dst_alpha", 0x0305, ONE_MINUS_DST_ALPHA)              \
    X(TAM_FACTOR_CONSTANT_COLOR, "constant_color", 0x8001, CONSTANT_COLOR)                             \
    X(TAM_FACTOR_ONE_MINUS_CONSTANT_COLOR, "one_minus_constant_color", 0x8002, ONE_MINUS_CONSTANT_COLOR)\
    X(TAM_FACTOR_CONSTANT_ALPHA, "constant_alpha", 0x8003, CONSTANT_ALPHA)                             \
    X(TAM_FACTOR_ONE_MINUS_CONSTANT_ALPHA, "one_minus_constant_alpha", 0x8004, ONE_MINUS_CONSTANT_ALPHA)\
    X(TAM_FACTOR_SRC_ALPHA_SATURATE, "src_alpha_saturate", 0x0308, SRC_ALPHA_SATURATE)

#define TAMARIN_BLEND_OPS(X)                                                                           \
    X(TAM_OP_DEFAULT, "default", 0x8006, FUNC_ADD)                                                     \
    X(TAM_OP_ADD, "add", 0x8006, FUNC_ADD)                                                             \
    X(TAM_OP_SUBTRACT, "subtract", 0x800A, FUNC_SUBTRACT)                                              \
    X(TAM_OP_REVERSE_SUBTRACT, "reverse_subtract", 0x800B, FUNC_REVERSE_SUBTRACT)                      \
    X(TAM_OP_MIN, "min", 0x8007, MIN)                                                                  \
    X(TAM_OP_MAX, "max", 0x8008, MAX)

#define TAMARIN_COMPARES(X)                                                                            \
    X(TAM_COMPARE_DEFAULT, "default", 0x0201, LESS)                                                    \
    X(TAM_COMPARE_NEVER, "never", 0x0200, NEVER)                                                       \
    X(TAM_COMPARE_LESS, "less", 0x0201, LESS)                                                          \
    X(TAM_COMPARE_EQUAL, "equal", 0x0202, EQUAL)                                                       \
    X(TAM_COMPARE_LEQUAL, "lequal", 0x0203, LEQUAL)                                                    \
    X(TAM_COMPARE_GREATER, "greater", 0x0204, GREATER)                                                 \
    X(TAM_COMPARE_NOTEQUAL, "notequal", 0x0205, NOTEQUAL)                                              \
    X(TAM_COMPARE_GEQUAL, "gequal", 0x0206, GEQUAL)                                                    \
    X(TAM_COMPARE_ALWAYS, "always", 0x0207, ALWAYS)

namespace tamarin {

template <class E>
struct GlStateName {
    E value;
    const char* name;
    std::uint32_t gl;
};

#define TAMARIN_GL_STATE_ROW(tam, name, gl, gl_name) {tam, name, gl},
inline constexpr GlStateName<tam_blend_factor> k_blend_factor_names[] = {TAMARIN_BLEND_FACTORS(TAMARIN_GL_STATE_ROW)};
inline constexpr GlStateName<tam_blend_op> k_blend_op_names[] = {TAMARIN_BLEND_OPS(TAMARIN_GL_STATE_ROW)};
inline constexpr GlStateName<tam_compare> k_compare_names[] = {TAMARIN_COMPARES(TAMARIN_GL_STATE_ROW)};
#undef TAMARIN_GL_STATE_ROW

namespace gl_state_names_detail {
template <class E, std::size_t N>
constexpr bool in_enum_order(const GlStateName<E> (&rows)[N]) {
    for (std::size_t k = 0; k < N; ++k)
        if (static_cast<std::size_t>(rows[k].value) != k) return false;
    return true;
}
}  // namespace gl_state_names_detail

static_assert(std::size(k_blend_factor_names) == TAM_FACTOR_COUNT_ &&
              gl_state_names_detail::in_enum_order(k_blend_factor_names));
static_assert(std::size(k_blend_op_names) == TAM_OP_COUNT_ && gl_state_names_detail::in_enum_order(k_blend_op_names));
static_assert(std::size(k_compare_names) == TAM_COMPARE_COUNT_ && gl_state_names_detail::in_enum_order(k_compare_names));

// The row of a tam value; a value past the table (a newer plugin's) gets row 0, the default.
template <class E, std::size_t N>
constexpr const GlStateName<E>& gl_state_row(const GlStateName<E> (&rows)[N], E value) {
    const auto k = static_cast<std::size_t>(value);
    return k < N ? rows[k] : rows[0];
}

}  // namespace tamarin

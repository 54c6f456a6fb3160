#include "gl/pass_state.h"

namespace tamarin::gl {

GLenum gl_factor(tam_blend_factor f) {
    switch (f) {
        case TAM_FACTOR_ZERO: return GL_ZERO;
        case TAM_FACTOR_SRC_COLOR: return GL_SRC_COLOR;
        case TAM_FACTOR_ONE_MINUS_SRC_COLOR: return GL_ONE_MINUS_SRC_COLOR;
        case TAM_FACTOR_DST_COLOR: return GL_DST_COLOR;
        case TAM_FACTOR_ONE_MINUS_DST_COLOR: return GL_ONE_MINUS_DST_COLOR;
        case TAM_FACTOR_SRC_ALPHA: return GL_SRC_ALPHA;
        case TAM_FACTOR_ONE_MINUS_SRC_ALPHA: return GL_ONE_MINUS_SRC_ALPHA;
        case TAM_FACTOR_DST_ALPHA: return GL_DST_ALPHA;
        case TAM_FACTOR_ONE_MINUS_DST_ALPHA: return GL_ONE_MINUS_DST_ALPHA;
        case TAM_FACTOR_CONSTANT_COLOR: return GL_CONSTANT_COLOR;
        case TAM_FACTOR_ONE_MINUS_CONSTANT_COLOR: return GL_ONE_MINUS_CONSTANT_COLOR;
        case TAM_FACTOR_CONSTANT_ALPHA: return GL_CONSTANT_ALPHA;
        case TAM_FACTOR_ONE_MINUS_CONSTANT_ALPHA: return GL_ONE_MINUS_CONSTANT_ALPHA;
        case TAM_FACTOR_SRC_ALPHA_SATURATE: return GL_SRC_ALPHA_SATURATE;
        default: return GL_ONE;
    }
}

GLenum gl_blend_op(tam_blend_op op) {
    switch (op) {
        case TAM_OP_SUBTRACT: return GL_FUNC_SUBTRACT;
        case TAM_OP_REVERSE_SUBTRACT: return GL_FUNC_REVERSE_SUBTRACT;
        case TAM_OP_MIN: return GL_MIN;
        case TAM_OP_MAX: return GL_MAX;
        default: return GL_FUNC_ADD;
    }
}

// "Nearer" is greater depth when depth is reversed, so the comparison mirrors.
GLenum gl_compare(tam_compare c, bool reversed) {
    switch (c) {
        case TAM_COMPARE_NEVER: return GL_NEVER;
        case TAM_COMPARE_EQUAL: return GL_EQUAL;
        case TAM_COMPARE_LEQUAL: return reversed ? GL_GEQUAL : GL_LEQUAL;
        case TAM_COMPARE_GREATER: return reversed ? GL_LESS : GL_GREATER;
        case TAM_COMPARE_NOTEQUAL: return GL_NOTEQUAL;
        case TAM_COMPARE_GEQUAL: return reversed ? GL_LEQUAL : GL_GEQUAL;
        case TAM_COMPARE_ALWAYS: return GL_ALWAYS;
        default: return reversed ? GL_GREATER : GL_LESS;
    }
}

}  // namespace tamarin::gl

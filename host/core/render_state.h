// Blend and depth state in GL's own terms, as plain data: the workspace's pass table writes
// it, a plugin's v1 shorthands expand into it, the plan holds it and the renderer maps it to
// GLenums. Here, below both the workspace and the plugin modules, so neither includes the other.
#pragma once

#include "tamarin/plugin.h"

namespace tamarin {

struct BlendState {
    bool enabled = false;
    tam_blend_factor src = TAM_FACTOR_ONE, dst = TAM_FACTOR_ZERO;
    tam_blend_op op = TAM_OP_ADD;
    tam_blend_factor src_alpha = TAM_FACTOR_ONE, dst_alpha = TAM_FACTOR_ZERO;
    tam_blend_op op_alpha = TAM_OP_ADD;
    bool operator==(const BlendState&) const = default;
};


// The v1 blend shorthands spelt out as GL factors: the one expansion the descriptor (a plugin's
// .blend) and the pass table (blend = "alpha") share.
inline BlendState blend_state_of(tam_blend blend) {
    BlendState s;
    switch (blend) {
        case TAM_BLEND_ALPHA: s = {true, TAM_FACTOR_SRC_ALPHA, TAM_FACTOR_ONE_MINUS_SRC_ALPHA, TAM_OP_ADD,
                                   TAM_FACTOR_SRC_ALPHA, TAM_FACTOR_ONE_MINUS_SRC_ALPHA, TAM_OP_ADD}; break;
        case TAM_BLEND_ADDITIVE: s = {true, TAM_FACTOR_ONE, TAM_FACTOR_ONE, TAM_OP_ADD,
                                      TAM_FACTOR_ONE, TAM_FACTOR_ONE, TAM_OP_ADD}; break;
        case TAM_BLEND_MULTIPLY: s = {true, TAM_FACTOR_DST_COLOR, TAM_FACTOR_ZERO, TAM_OP_ADD,
                                      TAM_FACTOR_DST_COLOR, TAM_FACTOR_ZERO, TAM_OP_ADD}; break;
        default: break;
    }
    return s;
}

struct DepthState {
    bool test = true;
    tam_compare func = TAM_COMPARE_LESS;  // as for standard depth; reversed depth mirrors it
    bool write = true;
    bool operator==(const DepthState&) const = default;
};

}  // namespace tamarin

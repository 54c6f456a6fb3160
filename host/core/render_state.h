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

struct DepthState {
    bool test = true;
    tam_compare func = TAM_COMPARE_LESS;  // as for standard depth; reversed depth mirrors it
    bool write = true;
    bool operator==(const DepthState&) const = default;
};

}  // namespace tamarin

// Shadertoy's inputs (its "Shader Inputs" panel) and the semantics that feed them, in one table:
// the plan declares them in the wrapper of a `shadertoy = true` pass, and they are conventional
// names (conventional_names.h) in any other shader.
#pragma once

#include "tamarin/plugin.h"

namespace tamarin {

struct NamedInput {
    const char* uniform;
    const char* glsl_type;
    unsigned array_length;  // 0 = not an array
    tam_semantic semantic;
};

// Exactly as Shadertoy declares them (iChannel0..3 are samplers, bound per pass: not here).
inline constexpr NamedInput k_shadertoy_inputs[] = {
    {"iResolution", "vec3", 0, TAM_SEMANTIC_RESOLUTION_ASPECT},
    {"iTime", "float", 0, TAM_SEMANTIC_TIME},
    {"iTimeDelta", "float", 0, TAM_SEMANTIC_TIME_DELTA},
    {"iFrame", "int", 0, TAM_SEMANTIC_FRAME},
    {"iFrameRate", "float", 0, TAM_SEMANTIC_FRAME_RATE},
    {"iChannelTime", "float", 4, TAM_SEMANTIC_CHANNEL_TIME},
    {"iChannelResolution", "vec3", 4, TAM_SEMANTIC_CHANNEL_RESOLUTION},
    {"iMouse", "vec4", 0, TAM_SEMANTIC_MOUSE},
    {"iDate", "vec4", 0, TAM_SEMANTIC_DATE},
    {"iSampleRate", "float", 0, TAM_SEMANTIC_SAMPLE_RATE},
};

}  // namespace tamarin

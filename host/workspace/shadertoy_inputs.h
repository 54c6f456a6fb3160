// Shadertoy's inputs (its "Shader Inputs" panel) and the semantics that feed them, in one table:
// the plan declares them in the wrapper of a `shadertoy = true` pass, and a single plain
// fragment shader (`tamarin replay shader.frag`) is bound by these names and glslViewer's.
#pragma once

#include <iterator>
#include <string_view>

namespace tamarin {

struct NamedInput {
    const char* uniform;
    const char* glsl_type;
    unsigned array_length;  // 0 = not an array
    const char* semantic;   // plugin/semantic_table.h's name
};

// Exactly as Shadertoy declares them (iChannel0..3 are samplers, bound per pass: not here).
inline constexpr NamedInput k_shadertoy_inputs[] = {
    {"iResolution", "vec3", 0, "resolution_aspect"},
    {"iTime", "float", 0, "time"},
    {"iTimeDelta", "float", 0, "time_delta"},
    {"iFrame", "int", 0, "frame"},
    {"iFrameRate", "float", 0, "frame_rate"},
    {"iChannelTime", "float", 4, "channel_time"},
    {"iChannelResolution", "vec3", 4, "channel_resolution"},
    {"iMouse", "vec4", 0, "mouse"},
    {"iDate", "vec4", 0, "date"},
    {"iSampleRate", "float", 0, "sample_rate"},
};

// The names glslViewer and The Book of Shaders give a plain `void main()` fragment shader.
inline constexpr NamedInput k_plain_shader_inputs[] = {
    {"u_resolution", "vec2", 0, "resolution"},
    {"u_time", "float", 0, "time"},
    {"u_time_delta", "float", 0, "time_delta"},
    {"u_frame", "int", 0, "frame"},
    {"u_mouse", "vec2", 0, "mouse"},
};

// The semantic a single shader's uniform of this name gets: Shadertoy's names, then the plain
// ones; null for any other name.
inline const NamedInput* named_input(std::string_view uniform) {
    for (const auto& input : k_shadertoy_inputs)
        if (uniform == input.uniform) return &input;
    for (const auto& input : k_plain_shader_inputs)
        if (uniform == input.uniform) return &input;
    return nullptr;
}

}  // namespace tamarin

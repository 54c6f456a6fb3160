#include "import/gl_states.h"

#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <utility>

#include "core/gl_state_names.h"

namespace tamarin::import {

namespace {

using EnumName = std::pair<uint32_t, const char*>;

template <class Table>
std::optional<std::string> lookup(const Table& table, uint32_t value) {
    for (const auto& [number, name] : table)
        if (number == value) return std::string(name);
    return std::nullopt;
}

// Blend factors, equations and comparisons are core/gl_state_names.h's rows (shared with the
// manifest reader and the renderer), taken GL number -> name here.
template <class E, std::size_t N>
constexpr auto names_by_gl(const GlStateName<E> (&rows)[N]) {
    std::array<EnumName, N - 1> table{};  // row 0, "default", is never written
    for (std::size_t k = 1; k < N; ++k) table[k - 1] = {rows[k].gl, rows[k].name};
    return table;
}
constexpr auto blend_factors = names_by_gl(k_blend_factor_names);
constexpr auto blend_equations = names_by_gl(k_blend_op_names);
constexpr auto compare_functions = names_by_gl(k_compare_names);
constexpr EnumName polygon_modes[] = {{0x1B00, "point"}, {0x1B01, "line"}, {0x1B02, "fill"}};
constexpr EnumName cull_faces[] = {{0x0404, "front"}, {0x0405, "back"}, {0x0408, "front_and_back"}};
constexpr EnumName front_faces[] = {{0x0900, "cw"}, {0x0901, "ccw"}};
constexpr EnumName wraps[] = {
    {0x2901, "repeat"}, {0x812F, "clamp"}, {0x2900, "clamp"},  // GL_CLAMP: the edge, as drivers treat it
    {0x8370, "mirror"}, {0x812D, "clamp_to_border"},
};

// The GL enums a pass's RmState names (glGet names of the state they set).
enum : uint32_t {
    gl_cull_face = 0x0B44, gl_cull_face_mode = 0x0B45, gl_front_face = 0x0B46,
    gl_depth_test = 0x0B71, gl_depth_writemask = 0x0B72, gl_depth_func = 0x0B74,
    gl_blend = 0x0BE2, gl_blend_dst = 0x0BE0, gl_blend_src = 0x0BE1, gl_blend_equation = 0x8009,
    gl_polygon_mode = 0x0B40, gl_line_width = 0x0B21, gl_point_size = 0x0B11,
    gl_color_writemask = 0x0C23, gl_alpha_test = 0x0BC0, gl_alpha_test_func = 0x0BC1, gl_alpha_test_ref = 0x0BC2,
    gl_texture_min_filter = 0x2801, gl_texture_mag_filter = 0x2800, gl_texture_wrap_s = 0x2802,
    gl_texture_wrap_t = 0x2803, gl_texture_wrap_r = 0x8072, gl_texture_max_anisotropy = 0x84FE,
    gl_texture_lod_bias = 0x8501,
};

std::string hex(uint32_t value) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%04X", value);
    return text;
}

class StateReader {
public:
    StateReader(const std::string& file, Diagnostics& notes) : m_file(file), m_notes(notes) {}

    void unknown(const StateValue& state, const char* what) {
        m_notes.add(Diagnostic::warning(m_file, state.line, 0,
                                        "render state " + (state.name.empty() ? hex(state.state) : state.name) + " (" +
                                            hex(state.state) + ") " + what + "; it is left at GL's default"));
    }

    template <class Table>
    void name(const StateValue& state, const Table& table, std::optional<std::string>& out) {
        if (auto found = lookup(table, state.value))
            out = *found;
        else
            unknown(state, ("has value " + hex(state.value) + ", which is not valid for it").c_str());
    }

private:
    const std::string& m_file;
    Diagnostics& m_notes;
};

}  // namespace

std::optional<std::string> blend_factor_name(uint32_t value) { return lookup(blend_factors, value); }
std::optional<std::string> blend_equation_name(uint32_t value) { return lookup(blend_equations, value); }
std::optional<std::string> compare_function_name(uint32_t value) { return lookup(compare_functions, value); }
std::optional<std::string> polygon_mode_name(uint32_t value) { return lookup(polygon_modes, value); }
std::optional<std::string> cull_face_name(uint32_t value) { return lookup(cull_faces, value); }
std::optional<std::string> front_face_name(uint32_t value) { return lookup(front_faces, value); }
std::optional<std::string> wrap_name(uint32_t value) { return lookup(wraps, value); }
float float_from_bits(uint32_t bits) { return std::bit_cast<float>(bits); }

PassStates translate_pass_states(const std::vector<StateValue>& states, const std::string& file, Diagnostics& notes) {
    PassStates out;
    StateReader reader(file, notes);
    for (const auto& state : states) {
        switch (state.state) {
        case gl_cull_face: out.cull = state.value != 0; break;
        case gl_cull_face_mode: reader.name(state, cull_faces, out.cull_face); break;
        case gl_front_face: reader.name(state, front_faces, out.front_face); break;
        case gl_depth_test: out.depth_test = state.value != 0; break;
        case gl_depth_writemask: out.depth_write = state.value != 0; break;
        case gl_depth_func: reader.name(state, compare_functions, out.depth_function); break;
        case gl_blend: out.blend = state.value != 0; break;
        case gl_blend_src: reader.name(state, blend_factors, out.blend_source); break;
        case gl_blend_dst: reader.name(state, blend_factors, out.blend_destination); break;
        case gl_blend_equation: reader.name(state, blend_equations, out.blend_equation); break;
        case gl_polygon_mode: reader.name(state, polygon_modes, out.polygon); break;
        case gl_line_width: out.line_width = float_from_bits(state.value); break;
        case gl_point_size: out.point_size = float_from_bits(state.value); break;
        case gl_alpha_test: out.alpha_test = state.value != 0; break;
        case gl_alpha_test_func: reader.name(state, compare_functions, out.alpha_function); break;
        case gl_alpha_test_ref: out.alpha_reference = float_from_bits(state.value); break;
        case gl_color_writemask:
            // One bit per channel, red in bit 0 (RenderMonkey packs the four booleans).
            out.color_mask = std::array<bool, 4>{(state.value & 1u) != 0, (state.value & 2u) != 0,
                                                 (state.value & 4u) != 0, (state.value & 8u) != 0};
            break;
        default: reader.unknown(state, "is not one Tamarin applies"); break;
        }
    }
    return out;
}

std::string filter_name(uint32_t min_filter, uint32_t /*mag_filter*/) {
    switch (min_filter) {
    case 0x2600: return "nearest";                                           // GL_NEAREST
    case 0x2601: return "bilinear";                                          // GL_LINEAR
    case 0x2700: case 0x2701: case 0x2702: return "bilinear";                // *_MIPMAP_NEAREST, NEAREST_MIPMAP_LINEAR
    case 0x2703: return "trilinear";                                         // GL_LINEAR_MIPMAP_LINEAR
    default: return "trilinear";
    }
}

SamplerStates translate_sampler_states(const std::vector<StateValue>& states, const std::string& file, Diagnostics& notes) {
    SamplerStates out;
    StateReader reader(file, notes);
    std::optional<uint32_t> min_filter, mag_filter;
    for (const auto& state : states) {
        switch (state.state) {
        case gl_texture_min_filter: min_filter = state.value; break;
        case gl_texture_mag_filter: mag_filter = state.value; break;
        case gl_texture_wrap_s: reader.name(state, wraps, out.wrap_s); break;
        case gl_texture_wrap_t: reader.name(state, wraps, out.wrap_t); break;
        case gl_texture_wrap_r: reader.name(state, wraps, out.wrap_r); break;
        case gl_texture_max_anisotropy: {
            float value = float_from_bits(state.value);
            if (std::isfinite(value) && value >= 1.0f) out.anisotropy = value;
            else reader.unknown(state, "holds no anisotropy of 1 or more");
            break;
        }
        case gl_texture_lod_bias: {
            float value = float_from_bits(state.value);
            if (std::isfinite(value)) out.lod_bias = value;
            else reader.unknown(state, "holds no finite LOD bias");
            break;
        }
        default: reader.unknown(state, "is not a texture state Tamarin applies"); break;
        }
    }
    if (min_filter || mag_filter) out.filter = filter_name(min_filter.value_or(0x2703), mag_filter.value_or(0x2601));
    if (out.anisotropy && *out.anisotropy > 1.0) out.filter = "anisotropic";
    return out;
}

}  // namespace tamarin::import

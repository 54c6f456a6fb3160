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
    {0x8370, "mirror"}, {0x812D, "border"},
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

// RenderMonkey's own numbering, which is what its .rfx files store in RmState (its
// RmDTDHeader/rm_registry define it; MeshLab's RenderMonkey loader, rfx_state.h, reads the same
// numbers): a pass state is 1 … 64, a texture state 1 … 12, and their values are RenderMonkey's
// 1-based lists, not GL enums. The GL enums above are still read, for hand-written projects.
enum : uint32_t {
    rm_front_face = 7, rm_cull_mode = 8, rm_point_size = 22, rm_line_width = 26, rm_polygon_front = 28,
    rm_polygon_back = 29, rm_alpha_enable = 41, rm_alpha_function = 42, rm_alpha_reference = 43,
    rm_depth_enable = 44, rm_depth_function = 45, rm_blend_enable = 46, rm_blend_source = 48,
    rm_blend_destination = 49, rm_blend_source_alpha = 50, rm_blend_destination_alpha = 51,
    rm_blend_equation = 52, rm_write_mask_color = 53, rm_write_mask_depth = 54,
    rm_texture_wrap_s = 1, rm_texture_wrap_t = 2, rm_texture_wrap_r = 3, rm_texture_min_filter = 4,
    rm_texture_mag_filter = 5, rm_texture_max_anisotropy = 7, rm_texture_lod_bias = 12,
    rm_largest_state = 0xFF,  // GL's state enums start at 0x0B00
};
// Indexed by STATE, for the report: the names RenderMonkey's editor shows ("" = unused number).
constexpr const char* rm_pass_state_names[] = {
    "", "GL_CurrentColor", "GL_SecondaryColor", "", "GL_ClearColor", "GL_ClearDepth", "GL_ShadeModel",
    "GL_FrontFace", "GL_CullMode", "GL_EdgeFlag", "", "", "", "", "GL_DepthNear", "GL_DepthFar", "",
    "GL_FogColor", "GL_FogDensity", "GL_FogStart", "GL_FogEnd", "GL_FogMode", "GL_PointSize", "GL_PointMin",
    "GL_PointMax", "GL_PointSmooth", "GL_LineWidth", "GL_LineSmooth", "GL_PolyFrontMode", "GL_PolyBackMode",
    "GL_PolySmooth", "GL_PolyOffsetFactor", "GL_PolyOffsetUnits", "GL_PolyOffsetPoint", "GL_PolyOffsetLine",
    "GL_PolyOffsetFill", "", "", "", "", "", "GL_AlphaEnable", "GL_AlphaFunction", "GL_AlphaReference",
    "GL_DepthEnable", "GL_DepthFunction", "GL_BlendEnable", "GL_BlendColor", "GL_BlendSourceRGB",
    "GL_BlendDestRGB", "GL_BlendSourceAlpha", "GL_BlendDestAlpha", "GL_BlendEquation", "GL_WriteMaskColor",
    "GL_WriteMaskDepth", "GL_VertexProgramTwoSideARB", "GL_StencilEnable", "GL_StencilFunction",
    "GL_StencilValueMask", "GL_StencilReference", "GL_StencilFail", "GL_StencilPassDepthFail",
    "GL_StencilPassDepthPass", "GL_WriteMaskStencil", "GL_ClearStencil",
};
// RenderMonkey's value lists (1-based), as the GL enums they stand for.
constexpr uint32_t rm_compare_functions[] = {0x0200, 0x0201, 0x0202, 0x0203, 0x0204, 0x0205, 0x0206, 0x0207};
constexpr uint32_t rm_blend_factors[] = {0, 1, 0x0300, 0x0301, 0x0306, 0x0307, 0x0302, 0x0303,
                                         0x0304, 0x0305, 0x8001, 0x8002, 0x8003, 0x8004, 0x0308};
constexpr uint32_t rm_blend_equations[] = {0x8006, 0x800A, 0x800B, 0x8007, 0x8008};  // add, subtract, reverse, min, max
constexpr uint32_t rm_polygon_modes[] = {0x1B00, 0x1B01, 0x1B02};                   // point, line, fill
constexpr uint32_t rm_cull_faces[] = {0, 0x0404, 0x0405, 0x0408};                   // none, front, back, both
constexpr uint32_t rm_front_faces[] = {0x0901, 0x0900};                             // ccw, cw
constexpr uint32_t rm_wraps[] = {0x2900, 0x812F, 0x2901, 0x812D, 0x8370};           // clamp, edge, repeat, border, mirror
// Filters are 0-based, 2 unused: nearest, linear, -, then the four mipmapped ones.
constexpr uint32_t rm_filters[] = {0x2600, 0x2601, 0, 0x2700, 0x2702, 0x2701, 0x2703};

// A RenderMonkey list entry as its GL enum; nullopt past the list (or at an unused number).
template <std::size_t N>
std::optional<uint32_t> rm_entry(const uint32_t (&list)[N], uint32_t value, uint32_t first = 1) {
    if (value < first || value - first >= N) return std::nullopt;
    return list[value - first];
}

// A float state's VALUE: its IEEE-754 bits, as RenderMonkey writes floats. A value below the
// smallest normal float's bits (a width of "2" written as the integer) is taken as the number.
double state_float(uint32_t value) {
    return value >= 0x00800000u ? static_cast<double>(std::bit_cast<float>(value)) : static_cast<double>(value);
}

std::string hex(uint32_t value) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%04X", value);
    return text;
}

class StateReader {
public:
    StateReader(const std::string& file, Diagnostics& notes) : m_file(file), m_notes(notes) {}

    void unknown(const StateValue& state, const char* what) {
        std::string number = state.state <= rm_largest_state ? "RenderMonkey state " + std::to_string(state.state) : hex(state.state);
        std::string name = state.name;
        if (name.empty() && state.state < std::size(rm_pass_state_names)) name = rm_pass_state_names[state.state];
        m_notes.add(Diagnostic::warning(m_file, state.line, 0,
                                        "render state " + (name.empty() ? number : name + " (" + number + ")") + " " + what +
                                            "; it is left at GL's default"));
    }

    template <class Table>
    void name(const StateValue& state, const Table& table, std::optional<std::string>& out) {
        name_gl(state, table, state.value, out);
    }

    // `gl`: the GL enum the state's value stands for (RenderMonkey's list entry), if any.
    template <class Table>
    void name_gl(const StateValue& state, const Table& table, std::optional<uint32_t> gl, std::optional<std::string>& out) {
        if (auto found = gl ? lookup(table, *gl) : std::nullopt)
            out = *found;
        else
            invalid_value(state);
    }

    void invalid_value(const StateValue& state) {
        auto value = state.state <= rm_largest_state ? std::to_string(state.value) : hex(state.value);
        unknown(state, ("has value " + value + ", which is not valid for it").c_str());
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

namespace {

// One RmState in RenderMonkey's numbering. Separate alpha blend factors and back-face polygon
// modes have no key of their own: they are taken when they agree with (or stand in for) the
// colour factors and the front mode, and reported when they differ.
void rm_pass_state(const StateValue& state, StateReader& reader, PassStates& out, PassStates& alpha_and_back) {
    // The value as an entry of one of RenderMonkey's lists, named by the GL table it stands for.
    auto listed = [&](const auto& table, const auto& list, std::optional<std::string>& into) {
        reader.name_gl(state, table, rm_entry(list, state.value), into);
    };
    switch (state.state) {
    case rm_front_face: listed(front_faces, rm_front_faces, out.front_face); break;
    case rm_cull_mode: {
        auto face = rm_entry(rm_cull_faces, state.value);
        if (face == 0u) out.cull = false;
        else if (face) {
            out.cull = true;
            reader.name_gl(state, cull_faces, face, out.cull_face);
        } else reader.invalid_value(state);
        break;
    }
    case rm_point_size: out.point_size = state_float(state.value); break;
    case rm_line_width: out.line_width = state_float(state.value); break;
    case rm_polygon_front: listed(polygon_modes, rm_polygon_modes, out.polygon); break;
    case rm_polygon_back: listed(polygon_modes, rm_polygon_modes, alpha_and_back.polygon); break;
    case rm_alpha_enable: out.alpha_test = state.value != 0; break;
    case rm_alpha_function: listed(compare_functions, rm_compare_functions, out.alpha_function); break;
    case rm_alpha_reference: out.alpha_reference = state_float(state.value); break;
    case rm_depth_enable: out.depth_test = state.value != 0; break;
    case rm_depth_function: listed(compare_functions, rm_compare_functions, out.depth_function); break;
    case rm_blend_enable: out.blend = state.value != 0; break;
    case rm_blend_source: listed(blend_factors, rm_blend_factors, out.blend_source); break;
    case rm_blend_destination: listed(blend_factors, rm_blend_factors, out.blend_destination); break;
    case rm_blend_source_alpha: listed(blend_factors, rm_blend_factors, alpha_and_back.blend_source); break;
    case rm_blend_destination_alpha: listed(blend_factors, rm_blend_factors, alpha_and_back.blend_destination); break;
    case rm_blend_equation: listed(blend_equations, rm_blend_equations, out.blend_equation); break;
    case rm_write_mask_color:  // one bit per channel, red in bit 0
        out.color_mask = std::array<bool, 4>{(state.value & 1u) != 0, (state.value & 2u) != 0, (state.value & 4u) != 0,
                                             (state.value & 8u) != 0};
        break;
    case rm_write_mask_depth: out.depth_write = state.value != 0; break;
    default: reader.unknown(state, "is not one Tamarin applies"); break;
    }
}

// Folds what rm_pass_state kept aside into `out`; `line` is the pass's first state, for the report.
void merge_alpha_and_back(PassStates& out, const PassStates& aside, const std::string& file, int line, Diagnostics& notes) {
    auto merge = [&](std::optional<std::string>& into, const std::optional<std::string>& other, const char* what) {
        if (!other) return;
        if (!into) into = other;
        else if (*into != *other)
            notes.add(Diagnostic::warning(file, line, 0, std::string(what) + " " + *other + " differs from " + *into +
                                                             "; both use " + *into));
    };
    merge(out.polygon, aside.polygon, "the back faces' polygon mode");
    merge(out.blend_source, aside.blend_source, "the alpha blend source");
    merge(out.blend_destination, aside.blend_destination, "the alpha blend destination");
}

}  // namespace

PassStates translate_pass_states(const std::vector<StateValue>& states, const std::string& file, Diagnostics& notes) {
    PassStates out, aside;
    StateReader reader(file, notes);
    for (const auto& state : states) {
        if (state.state <= rm_largest_state) {
            rm_pass_state(state, reader, out, aside);
            continue;
        }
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
        case gl_line_width: out.line_width = state_float(state.value); break;
        case gl_point_size: out.point_size = state_float(state.value); break;
        case gl_alpha_test: out.alpha_test = state.value != 0; break;
        case gl_alpha_test_func: reader.name(state, compare_functions, out.alpha_function); break;
        case gl_alpha_test_ref: out.alpha_reference = state_float(state.value); break;
        case gl_color_writemask:
            // One bit per channel, red in bit 0 (RenderMonkey packs the four booleans).
            out.color_mask = std::array<bool, 4>{(state.value & 1u) != 0, (state.value & 2u) != 0,
                                                 (state.value & 4u) != 0, (state.value & 8u) != 0};
            break;
        default: reader.unknown(state, "is not one Tamarin applies"); break;
        }
    }
    if (!states.empty()) merge_alpha_and_back(out, aside, file, states.front().line, notes);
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
        StateValue gl = state;  // RenderMonkey's numbering, as the GL enums it stands for
        if (state.state <= rm_largest_state) {
            constexpr uint32_t states_by_rm[] = {gl_texture_wrap_s, gl_texture_wrap_t, gl_texture_wrap_r,
                                                 gl_texture_min_filter, gl_texture_mag_filter};
            if (state.state >= 1 && state.state <= 5) {
                gl.state = states_by_rm[state.state - 1];
                auto value = state.state <= 3 ? rm_entry(rm_wraps, state.value) : rm_entry(rm_filters, state.value, 0);
                if (!value || *value == 0) {
                    reader.invalid_value(state);
                    continue;
                }
                gl.value = *value;
            } else if (state.state == rm_texture_max_anisotropy || state.state == rm_texture_lod_bias) {
                gl.state = state.state == rm_texture_lod_bias ? gl_texture_lod_bias : gl_texture_max_anisotropy;
                gl.value = std::bit_cast<uint32_t>(static_cast<float>(state_float(state.value)));
            } else {
                reader.unknown(state, "is not a texture state Tamarin applies");
                continue;
            }
        }
        switch (gl.state) {
        case gl_texture_min_filter: min_filter = gl.value; break;
        case gl_texture_mag_filter: mag_filter = gl.value; break;
        case gl_texture_wrap_s: reader.name_gl(state, wraps, gl.value, out.wrap_s); break;
        case gl_texture_wrap_t: reader.name_gl(state, wraps, gl.value, out.wrap_t); break;
        case gl_texture_wrap_r: reader.name_gl(state, wraps, gl.value, out.wrap_r); break;
        case gl_texture_max_anisotropy: {
            double value = state_float(gl.value);
            if (std::isfinite(value) && value >= 1.0) out.anisotropy = value;
            else reader.unknown(state, "holds no anisotropy of 1 or more");
            break;
        }
        case gl_texture_lod_bias: {
            double value = state_float(gl.value);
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

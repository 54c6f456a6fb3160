// Turning the states a project stores (RenderMonkey's RmState, Shader Designer's processor
// blocks) into the names a workspace uses. RenderMonkey numbers its states and their values
// itself (GL_CullMode is state 8, its value 3 is "back"; gl_states.cpp holds the lists); a
// state given as the GL enum it sets (GL_CULL_FACE, 0x0B44) with a GL enum value is read too.
// A float (line width, anisotropy, LOD bias) is its IEEE-754 bits.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "import/effect_project.h"

namespace tamarin::import {

// GL enum -> the workspace's lower-case name without the GL_ prefix ("src_alpha", "lequal",
// "func_add" -> "add", "line"); nullopt for a value that is not one of them.
std::optional<std::string> blend_factor_name(uint32_t value);
std::optional<std::string> blend_equation_name(uint32_t value);
std::optional<std::string> compare_function_name(uint32_t value);
std::optional<std::string> polygon_mode_name(uint32_t value);
std::optional<std::string> cull_face_name(uint32_t value);   // GL_BACK -> "back", GL_FRONT_AND_BACK -> "front_and_back"
std::optional<std::string> front_face_name(uint32_t value);  // GL_CCW -> "ccw"
std::optional<std::string> wrap_name(uint32_t value);        // repeat | clamp | mirror | border

struct PassStates {                 // what a pass's states set; unset = GL's default
    std::optional<bool> cull;
    std::optional<std::string> cull_face, front_face;
    std::optional<bool> depth_test, depth_write;
    std::optional<std::string> depth_function;
    std::optional<bool> blend;
    std::optional<std::string> blend_source, blend_destination, blend_equation;
    std::optional<std::string> polygon;
    std::optional<double> line_width, point_size;
    std::optional<std::array<bool, 4>> color_mask;
    std::optional<bool> alpha_test;
    std::optional<std::string> alpha_function;
    std::optional<double> alpha_reference;
};

struct SamplerStates {              // what an RmTextureObject's states set
    std::optional<std::string> filter;  // nearest | bilinear | trilinear | anisotropic
    std::optional<std::string> wrap_s, wrap_t, wrap_r;
    std::optional<double> anisotropy, lod_bias;
};

// Each state that is not understood (or has a value that is not valid for it) is a warning at
// its line in `notes`, naming the state; `file` is the project's display name.
PassStates translate_pass_states(const std::vector<StateValue>& states, const std::string& file, Diagnostics& notes);
SamplerStates translate_sampler_states(const std::vector<StateValue>& states, const std::string& file, Diagnostics& notes);

// GL_NEAREST … GL_LINEAR_MIPMAP_LINEAR (min) with GL_NEAREST/GL_LINEAR (mag) -> a filter name.
std::string filter_name(uint32_t min_filter, uint32_t mag_filter);

}  // namespace tamarin::import

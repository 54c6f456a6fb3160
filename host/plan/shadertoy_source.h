// A Shadertoy pass's fragment shader as the driver sees it: the user's file, which defines
// mainImage(out vec4, in vec2) and no main, included by a GLSL ES 3.00 wrapper that declares
// Shadertoy's inputs (workspace/shadertoy_inputs.h) and calls mainImage from main. The file is
// an #include, so it keeps its own source-string number: the driver's errors name its lines.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/expected.h"
#include "plan/shader_source.h"

namespace tamarin {

// The library's vertex shader for a Shadertoy pass that names none.
inline constexpr const char* k_shadertoy_vertex_shader = "tamarin/shadertoy.vert";

// `image_pass`: the pass draws into the frame, whose alpha Shadertoy sets to 1; a buffer keeps
// the alpha mainImage wrote.
Expected<gl::ShaderSource> load_shadertoy_source(const std::filesystem::path& file,
                                                 const std::vector<std::filesystem::path>& include_dirs,
                                                 const std::vector<std::filesystem::path>& roots, bool image_pass);

// The wrapper's text for the file `name` in the wrapper's folder (for tests and the README).
std::string shadertoy_wrapper_text(const std::string& name, bool image_pass);

}  // namespace tamarin

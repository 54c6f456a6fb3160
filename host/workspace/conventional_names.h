// Uniform names other tools feed by convention (Shadertoy's iTime, iResolution …; glslViewer's
// u_time, u_resolution, u_mouse …; the names Tamarin's own templates and examples use), bound to
// their semantic when neither the plugin nor the workspace gives the uniform a value or a
// semantic: a shader written for one of them runs here without a [technique.semantics] line. An
// explicit binding always wins. The renderer binds them at reflection (render/program_binding),
// and a single shader file's workspace at their declarations (manifest/shader_file_workspace).
#pragma once

#include <optional>
#include <string_view>

#include "tamarin/plugin.h"

namespace tamarin {

struct ConventionalName {
    std::string_view uniform;
    tam_semantic semantic;
    std::string_view convention;  // whose name it is, for the "bound by name" note
};

// The semantic a uniform of this name is fed by convention, or nullopt.
std::optional<ConventionalName> conventional_name(std::string_view uniform);

}  // namespace tamarin

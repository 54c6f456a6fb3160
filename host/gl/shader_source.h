// Shader text as the driver sees it: one file with its #include directives resolved by the
// host, each included file given its own GLSL source-string number through #line, so the
// driver's log can be mapped back to the right file and line.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/expected.h"

namespace tamarin::gl {

struct ShaderSource {
    std::string text;                              // what glShaderSource receives
    std::vector<std::string> files;                // display path per source-string number
    std::vector<std::filesystem::path> dependencies;  // every file read, the root first
    int version = 110;                             // from #version; 110 when absent (GLSL rule)
    bool compatibility = false;                    // needs a compatibility-profile context
};

// Reads `file`, resolving `#include "name"` against the including file's folder, then each of
// `include_dirs`. `display` is how diagnostics name the root file. A missing include or an
// include cycle is an error at the directive's line and column.
//
// `assumed_version` (when not 0) is the #version put in front of a file that has none, with a
// #line so line numbers stay the file's own; the file's text itself is never changed.
Expected<ShaderSource> load_shader_source(const std::filesystem::path& file,
                                          const std::string& display,
                                          const std::vector<std::filesystem::path>& include_dirs,
                                          int assumed_version = 0);

// The same from text already in memory (tests, generated shaders).
Expected<ShaderSource> preprocess_shader_text(const std::string& text, const std::string& display,
                                              const std::filesystem::path& folder,
                                              const std::vector<std::filesystem::path>& include_dirs,
                                              int assumed_version = 0);

}  // namespace tamarin::gl

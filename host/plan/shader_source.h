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

// An included file's lines are numbered source × k_source_line_stride + line in `text` (as well
// as carrying their #line source number): Mesa reports source 0 for an error inside a function
// body that an #include expanded into, and the line alone then still names the file. Up to
// 213 included files per stage are numbered so; later ones keep plain numbers.
constexpr int k_source_line_stride = 10'000'000;
// The file and line a driver reported (`file` as mapped from its source number), corrected
// from the line when it encodes an included file's.
void locate_source_line(const ShaderSource& source, std::string& file, int& line);

// Limits on what one shader may make the host read; each is an error naming the file and line.
constexpr std::size_t k_max_shader_file_bytes = 4u << 20;   // one file
constexpr std::size_t k_max_shader_text_bytes = 16u << 20;  // the text with every include expanded
constexpr std::size_t k_max_shader_line_bytes = 256u << 10;
constexpr std::size_t k_max_include_depth = 32;

// Reads `file`, resolving `#include "name"` against the including file's folder, then each of
// `include_dirs`. `display` is how diagnostics name the root file. A missing include, an
// include cycle, an include outside `roots` or past a limit is an error at the directive's line
// and column. Only regular files are read (never a FIFO or a device).
//
// `roots` (when not empty) are the folders every file read must lie in once symlinks and `..`
// are resolved: the workspace and the shader library.
//
// `assumed_version` (when not 0) is the #version put in front of a file that has none, with a
// #line so line numbers stay the file's own; the file's text itself is never changed.
// `assumed_compatibility` adds the compatibility profile (150 and later; before 150 there is
// no profile and the text needs a compatibility context anyway).
Expected<ShaderSource> load_shader_source(const std::filesystem::path& file,
                                          const std::string& display,
                                          const std::vector<std::filesystem::path>& include_dirs,
                                          int assumed_version = 0,
                                          const std::vector<std::filesystem::path>& roots = {},
                                          bool assumed_compatibility = false);

// The same from text already in memory (tests, generated shaders).
Expected<ShaderSource> preprocess_shader_text(const std::string& text, const std::string& display,
                                              const std::filesystem::path& folder,
                                              const std::vector<std::filesystem::path>& include_dirs,
                                              int assumed_version = 0,
                                              const std::vector<std::filesystem::path>& roots = {},
                                              bool assumed_compatibility = false);

}  // namespace tamarin::gl

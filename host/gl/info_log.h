// Turns a driver's compile or link log into Diagnostics with the right file and line. Mesa
// ("0:12(7): error: …"), NVIDIA ("0(12) : error C1008: …") and AMD/Intel ("ERROR: 0:12: …")
// formats are understood; a line in none of them is kept as a message without a line.
#pragma once

#include <string>
#include <vector>

#include "core/diagnostic.h"

namespace tamarin::gl {

// `files` maps GLSL source-string numbers to display paths; `fallback_file` names lines that
// carry no number (link logs).
Diagnostics parse_info_log(const std::string& log, const std::vector<std::string>& files,
                           const std::string& fallback_file);

// glGetError's code by its name, with the number: "GL_INVALID_OPERATION (0x0502)".
std::string error_name(unsigned error);

}  // namespace tamarin::gl

// A small TOML file of replay's own (a suite, an expectations list) read whole and parsed, its
// errors at file, line and column. The manifest has its own reader (workspace/).
#pragma once

#include <filesystem>
#include <string>

#include <toml++/toml.h>

#include "core/expected.h"

namespace tamarin {

// `what` names the flag in errors ("--suite: cannot read the file").
Expected<toml::table> read_toml_file(const std::filesystem::path& file, const std::string& what);

// An error at `where` in `file`.
Diagnostic toml_error(const std::string& file, const toml::source_region& where, const std::string& message);

}  // namespace tamarin

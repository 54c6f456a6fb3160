// How Tamarin writes workspace.toml text: one escaper for strings and keys, one number format,
// and a whole Workspace as text (write_workspace), used by the importer (import/) and by the
// window's targeted edits (manifest_edit). Whatever they write reads back through the one
// reader (toml_reader.h) as what was meant.
#pragma once

#include <functional>
#include <utility>
#include <vector>

#include <string>
#include <string_view>
#include <vector>

#include "workspace/workspace.h"

namespace tamarin {

// A TOML basic string, quoted: `"`, `\` and every control character TOML forbids raw
// (U+0000..U+001F, U+007F) are escaped; any other byte, UTF-8 included, is kept as it is.
// It is core/quoted_string.h's (JSON's basic strings escape the same way).
std::string toml_string(std::string_view text);

// A key: bare when TOML allows it bare ([A-Za-z0-9_-]+), else a quoted string.
std::string toml_key(std::string_view key);

// A number: the shortest text that reads back as the same float (the precision the GPU gets)
// when the value is one, else as the same double; always with a decimal point or an exponent,
// so that it stays a TOML float. A value that is not finite is written as TOML spells it
// (nan, inf, -inf): the reader then refuses it at its line ("must be a finite number"), where
// a substitute such as 0 would change the look with nothing said.
std::string toml_number(double value);

// One number, or an array of them: `0.5` or `[1.0, 0.5, 0.25]`.
std::string toml_numbers(const std::vector<double>& values);

// The whole manifest of `workspace`: [workspace], [scene], each [[technique]] with its tables,
// passes and targets, [replay]; only values that differ from the defaults, paths relative to the
// workspace (or to the asset folder a file lies in). Loading the text in the workspace's folder
// gives the same Workspace again (tests/workspace: write_workspace_test), but for the comments
// (ManifestComment), which are written above their tables and not read back.
std::string write_workspace(const Workspace& workspace);

// write_compute.cpp: a pass's compute and resource keys as (key, value) lines, and one
// [[technique.buffer]] table; `path` writes a resolved path as the manifest names it.
std::vector<std::pair<std::string, std::string>> pass_resource_lines(
    const PassResources& resources, const std::function<std::string(const std::filesystem::path&)>& path);
std::string buffer_table(const BufferEntry& buffer, const std::function<std::string(const std::filesystem::path&)>& path);

}  // namespace tamarin

// Bounds on a manifest's shape, checked on its text before toml++ parses it: toml++ descends
// recursively into nested arrays, inline tables and dotted keys, and an 80 KB manifest with a
// 40,000-part dotted key overflowed the stack inside it.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "core/expected.h"

namespace tamarin {

constexpr std::size_t k_max_manifest_bytes = 1u << 20;
constexpr int k_max_manifest_nesting = 32;     // arrays and inline tables inside each other
constexpr int k_max_manifest_key_parts = 32;   // a.b.c… in one key or table header
// A technique's name and a plugin's name each become a file name (out/NAME/, libtamarin_NAME.so),
// which the file system limits to 255 bytes: past this the error is the manifest's, at its line.
constexpr std::size_t k_max_technique_name = 128;

// Scans `text` (outside strings and comments) for nesting and dotted keys past the limits; the
// error points at the line and column where the limit is crossed.
Status check_manifest_nesting(std::string_view text, const std::string& file);

}  // namespace tamarin

// Writing image files so that no reader ever sees half of one: the bytes go to a hidden file in
// the target's folder, which is then renamed over the target (rename is atomic within a folder).
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "core/atomic_file.h"
#include "core/expected.h"

namespace tamarin::detail {

// The temporary's name: core's, so every writer's leftovers are recognised as such.
using tamarin::temporary_path;

// Creates the target's folder when it is missing. Errors name `target`.
Status make_parent_folder(const std::filesystem::path& target);

// Writes `bytes` to `file` (not atomically: for temporary files). Errors name `file`.
Status write_bytes(const std::filesystem::path& file, std::span<const std::uint8_t> bytes);

// Renames `temp` over `target`, removing `temp` when that fails. Errors name `target`.
Status replace_file(const std::filesystem::path& temp, const std::filesystem::path& target);

}  // namespace tamarin::detail

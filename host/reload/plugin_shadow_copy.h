// Plugins are loaded from a private copy (the habit of fungos/cr): dlopen never maps the file
// the compiler is rewriting, a new build never changes the code of a loaded one, and dlopen of
// a new copy's path is never answered with the cached old handle.
#pragma once

#include <filesystem>

#include "core/elf_file.h"  // is_complete_elf: a half-written library is not ready yet
#include "core/expected.h"

namespace tamarin {


// Copies `library` to a path in `shadow_dir` (created when missing) that no other call uses:
// "<stem>.<counter>-<pid>.so". The copy is checked with is_complete_elf, so a library caught
// while being written is refused (and no copy is left behind); the caller retries on its next
// change. Errors name the library.
Expected<std::filesystem::path> make_shadow_copy(const std::filesystem::path& library,
                                                 const std::filesystem::path& shadow_dir);

}  // namespace tamarin

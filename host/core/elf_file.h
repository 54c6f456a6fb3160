// Whether a file is a whole ELF shared library: a truncated one mapped by dlopen faults with
// SIGBUS when the missing pages are touched, long after the open succeeded.
#pragma once

#include <filesystem>

namespace tamarin {

// True when `file` is a readable ELF file (32- or 64-bit, this machine's byte order) whose size
// covers its header, every segment of its program header table and its section header table
// (written last by linkers). False for a half-written or truncated library.
bool is_complete_elf(const std::filesystem::path& file);

}  // namespace tamarin

// Reading a file the user named, safely: only regular files (a FIFO would block forever, a
// character device never ends), with a size cap checked before reading, and optionally only
// inside a set of root folders after every symlink and `..` is resolved.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/expected.h"

namespace tamarin {

struct FileLimits {
    std::uint64_t max_bytes = 64u << 20;
    // When not empty, the file's real path must lie inside one of these folders (each resolved
    // the same way). Empty: anywhere.
    std::vector<std::filesystem::path> roots;
};

// The real path of `file` (symlinks resolved) when it is a regular file within the limits; the
// error says what it is instead ("a FIFO", "a directory") or which limit it breaks, with the
// file's name as given.
Expected<std::filesystem::path> check_readable_file(const std::filesystem::path& file, const FileLimits& limits);

// check_readable_file, then the whole contents. The file is opened non-blocking and checked
// again on the open descriptor, so swapping it for a FIFO in between does not hang the reader.
Expected<std::string> read_file_contents(const std::filesystem::path& file, const FileLimits& limits);

// True when `path` is `folder` or inside it, compared component by component, so "/a/bc" is
// not inside "/a/b" as a string prefix would have it. Neither is resolved here: pass real paths.
bool is_within(const std::filesystem::path& path, const std::filesystem::path& folder);

}  // namespace tamarin

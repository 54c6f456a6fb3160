// A fresh folder under the system temp dir for one test, removed with everything in it, and
// the small file writers the reload tests share.
#pragma once

#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <string_view>

namespace tamarin::testing {

class ReloadTempFolder {
public:
    ReloadTempFolder() {
        std::random_device random;
        const auto base = std::filesystem::temp_directory_path();
        do {
            m_path = base / ("tamarin_reload_test_" + std::to_string(random()) +
                             std::to_string(random()));
        } while (!std::filesystem::create_directory(m_path));
        // /tmp may be a symlink; the watcher reports paths below the folder it was given.
        m_path = std::filesystem::canonical(m_path);
    }
    ~ReloadTempFolder() {
        std::error_code ignored;
        std::filesystem::remove_all(m_path, ignored);
    }
    ReloadTempFolder(const ReloadTempFolder&) = delete;
    ReloadTempFolder& operator=(const ReloadTempFolder&) = delete;

    const std::filesystem::path& path() const { return m_path; }

private:
    std::filesystem::path m_path;
};

// Creates or truncates, then writes (what most programs do).
inline void write_file(const std::filesystem::path& file, std::string_view bytes) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

// Writes through open(2) with the given flags, e.g. O_WRONLY alone for an in-place rewrite.
inline bool write_with_flags(const std::filesystem::path& file, std::string_view bytes, int flags) {
    const int fd = ::open(file.c_str(), flags | O_CLOEXEC, 0644);
    if (fd < 0) return false;
    const bool ok = ::write(fd, bytes.data(), bytes.size()) == static_cast<ssize_t>(bytes.size());
    return ::close(fd) == 0 && ok;
}

inline std::string read_file(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

}  // namespace tamarin::testing

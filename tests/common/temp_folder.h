// The one "fresh temp folder for one test" helper the test suites share: a unique folder under
// the system temp dir, removed with everything in it when the TempFolder goes out of scope.
#pragma once

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <string_view>

namespace tamarin::testing {

class TempFolder {
public:
    explicit TempFolder(std::string_view prefix = "tamarin_test_") {
        std::random_device random;
        const auto base = std::filesystem::temp_directory_path();
        do {
            m_path = base / (std::string(prefix) + std::to_string(random()) + std::to_string(random()));
        } while (!std::filesystem::create_directory(m_path));
        // /tmp may itself be a symlink; code under test often reports canonical paths.
        m_path = std::filesystem::canonical(m_path);
    }
    ~TempFolder() {
        std::error_code ignored;
        std::filesystem::remove_all(m_path, ignored);
    }
    TempFolder(const TempFolder&) = delete;
    TempFolder& operator=(const TempFolder&) = delete;

    const std::filesystem::path& path() const { return m_path; }

    // Writes `text` to path()/relative, creating folders. One leading newline is dropped so
    // that a raw string's first line is line 1 of the file.
    std::filesystem::path write(const std::string& relative, std::string_view text = "") const {
        if (!text.empty() && text.front() == '\n') text.remove_prefix(1);
        const auto file = m_path / relative;
        std::filesystem::create_directories(file.parent_path());
        std::ofstream(file, std::ios::binary) << text;
        return file;
    }

private:
    std::filesystem::path m_path;
};

}  // namespace tamarin::testing

// 64-bit FNV-1a over a file's bytes. The watcher compares these so that a touch, or an editor
// rewriting identical bytes, is not reported as a change.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string_view>

namespace tamarin {

class ContentHash {
public:
    static constexpr std::uint64_t offset_basis = 14695981039346656037ull;
    static constexpr std::uint64_t prime = 1099511628211ull;

    void update(const void* data, std::size_t size);
    std::uint64_t value() const { return m_value; }

    static std::uint64_t of(std::string_view bytes);
    // The hash of a regular file's bytes (symlinks followed); nullopt when it is missing, not a
    // regular file, or cannot be read.
    static std::optional<std::uint64_t> of_file(const std::filesystem::path& file);

private:
    std::uint64_t m_value = offset_basis;
};

}  // namespace tamarin

// The folder a fuzz target writes its input into when the entry it fuzzes reads a file: the
// run's own folder (TAMARIN_FUZZ_SCRATCH, made and removed by tests/fuzz/fuzz.sh, on tmpfs), so
// that millions of writes never touch a disk and nothing is left behind.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string_view>

namespace tamarin::fuzz {

inline const std::filesystem::path& scratch_folder() {
    static const std::filesystem::path folder = [] {
        const char* given = std::getenv("TAMARIN_FUZZ_SCRATCH");
        if (!given || !*given) {
            std::fprintf(stderr, "set TAMARIN_FUZZ_SCRATCH to an empty folder (tests/fuzz/fuzz.sh does)\n");
            std::abort();
        }
        return std::filesystem::path(given);
    }();
    return folder;
}

inline void write_file(const std::filesystem::path& file, std::string_view bytes) {
    std::filesystem::create_directories(file.parent_path());
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

}  // namespace tamarin::fuzz

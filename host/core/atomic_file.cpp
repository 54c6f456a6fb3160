#include "core/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace tamarin {

namespace fs = std::filesystem;

Status write_file_atomically(const fs::path& file, std::string_view contents) {
    auto fail = [&](const std::string& what) {
        return Diagnostic::error(file.string(), 0, 0, "cannot write the file: " + what);
    };
    std::error_code ec;
    if (file.has_parent_path()) {
        fs::create_directories(file.parent_path(), ec);
        if (ec) return fail("cannot create folder '" + file.parent_path().string() + "': " + ec.message());
    }
    // Unique across threads and processes, so concurrent writers never share a temporary.
    static std::atomic<unsigned> counter{0};
    const fs::path temp = file.parent_path() / ("." + file.filename().string() + ".tmp-" +
                                                std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::FILE* out = std::fopen(temp.c_str(), "wb");
    if (!out) return fail(std::strerror(errno));
    const bool written = std::fwrite(contents.data(), 1, contents.size(), out) == contents.size();
    const int write_errno = errno;
    const bool closed = std::fclose(out) == 0;
    if (!written || !closed) {
        const int error = !written ? write_errno : errno;
        fs::remove(temp, ec);
        return fail(std::strerror(error));
    }
    fs::rename(temp, file, ec);
    if (ec) {
        const std::string reason = ec.message();
        fs::remove(temp, ec);
        return fail("cannot replace it: " + reason);
    }
    return ok_status();
}

}  // namespace tamarin

#include "image/atomic_write.h"

#include "core/fd_io.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <system_error>

namespace tamarin::detail {

namespace fs = std::filesystem;

Status make_parent_folder(const fs::path& target) {
    if (!target.has_parent_path()) return ok_status();
    std::error_code ec;
    fs::create_directories(target.parent_path(), ec);
    if (ec)
        return Diagnostic::error(target.string(), 0, 0,
                                 "cannot write image: cannot create directory '" +
                                     target.parent_path().string() + "': " + ec.message());
    return ok_status();
}

Status write_bytes(const fs::path& file, std::span<const std::uint8_t> bytes) {
    auto fail = [&](int error) {
        return Diagnostic::error(file.string(), 0, 0,
                                 std::string("cannot write image: ") + std::strerror(error));
    };
    UniqueFd fd(::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644));
    if (!fd) return fail(errno);
    if (!write_all(fd.get(), bytes.data(), bytes.size())) {
        const int error = errno;
        fd.reset();
        std::error_code ec;
        fs::remove(file, ec);
        return fail(error);
    }
    if (!fd.close()) {
        const int error = errno;
        std::error_code ec;
        fs::remove(file, ec);
        return fail(error);
    }
    return ok_status();
}

Status replace_file(const fs::path& temp, const fs::path& target) {
    std::error_code ec;
    fs::rename(temp, target, ec);
    if (ec) {
        const std::string message = ec.message();
        fs::remove(temp, ec);
        return Diagnostic::error(target.string(), 0, 0,
                                 "cannot write image: cannot replace the file: " + message);
    }
    return ok_status();
}

}  // namespace tamarin::detail

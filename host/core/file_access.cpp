#include "core/file_access.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace tamarin {

namespace fs = std::filesystem;

namespace {

const char* kind_of(mode_t mode) {
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

std::string megabytes(std::uint64_t bytes) {
    const double mb = static_cast<double>(bytes) / (1024.0 * 1024.0);
    char text[32];
    std::snprintf(text, sizeof text, mb >= 10 ? "%.0f MiB" : "%.1f MiB", mb);
    return text;
}

Status check_stat(const fs::path& file, const struct stat& info, const FileLimits& limits) {
    if (!S_ISREG(info.st_mode))
        return Diagnostic::error(file.string(), 0, 0, std::string("cannot read: it is ") + kind_of(info.st_mode) +
                                                          ", not a regular file");
    if (static_cast<std::uint64_t>(info.st_size) > limits.max_bytes)
        return Diagnostic::error(file.string(), 0, 0,
                                 "cannot read: the file is " + megabytes(static_cast<std::uint64_t>(info.st_size)) +
                                     ", over the limit of " + megabytes(limits.max_bytes));
    return ok_status();
}

}  // namespace

bool is_within(const fs::path& path, const fs::path& folder) {
    auto p = path.begin();
    for (const auto& part : folder) {
        if (part.empty()) continue;  // a trailing separator yields an empty last element
        while (p != path.end() && p->empty()) ++p;
        if (p == path.end() || *p != part) return false;
        ++p;
    }
    return true;
}

Expected<fs::path> check_readable_file(const fs::path& file, const FileLimits& limits) {
    std::error_code ec;
    const fs::path real = fs::canonical(file, ec);
    if (ec) return Diagnostic::error(file.string(), 0, 0, "cannot read: " + ec.message());
    if (!limits.roots.empty()) {
        const bool inside = std::any_of(limits.roots.begin(), limits.roots.end(), [&](const fs::path& root) {
            std::error_code root_ec;
            const fs::path real_root = fs::weakly_canonical(root, root_ec);
            return !root_ec && is_within(real, real_root);
        });
        if (!inside) {
            std::string list;
            for (const auto& root : limits.roots) list += (list.empty() ? "" : ", ") + root.string();
            return Diagnostic::error(file.string(), 0, 0,
                                     "refused: the file lies outside the folders it may be read from (" + list +
                                         ")" + (real != file ? " once symlinks and '..' are resolved" : ""));
        }
    }
    struct stat info {};
    if (::stat(real.c_str(), &info) != 0)
        return Diagnostic::error(file.string(), 0, 0, std::string("cannot read: ") + std::strerror(errno));
    if (auto status = check_stat(file, info, limits); !status) return status.error();
    return real;
}

Expected<std::string> read_file_contents(const fs::path& file, const FileLimits& limits) {
    auto real = check_readable_file(file, limits);
    if (!real) return real.error();
    // O_NONBLOCK: opening a FIFO that replaced the file since the check returns at once.
    const int fd = ::open(real->c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
    if (fd < 0) return Diagnostic::error(file.string(), 0, 0, std::string("cannot read: ") + std::strerror(errno));
    struct stat info {};
    if (::fstat(fd, &info) != 0) {
        const int error = errno;
        ::close(fd);
        return Diagnostic::error(file.string(), 0, 0, std::string("cannot read: ") + std::strerror(error));
    }
    if (auto status = check_stat(file, info, limits); !status) {
        ::close(fd);
        return status.error();
    }
    std::string contents;
    contents.resize(static_cast<std::size_t>(info.st_size));
    std::size_t done = 0;
    while (done < contents.size()) {
        const ssize_t n = ::read(fd, contents.data() + done, contents.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            const int error = errno;
            ::close(fd);
            return Diagnostic::error(file.string(), 0, 0, std::string("cannot read: ") + std::strerror(error));
        }
        if (n == 0) break;  // shrank while reading: what is there
        done += static_cast<std::size_t>(n);
    }
    ::close(fd);
    contents.resize(done);
    return contents;
}

}  // namespace tamarin

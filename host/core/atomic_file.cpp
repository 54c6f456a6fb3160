#include "core/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <optional>
#include <random>
#include <sys/stat.h>

namespace tamarin {

namespace fs = std::filesystem;

fs::path temporary_path(const fs::path& target, const std::string& extension) {
    static std::atomic<unsigned> counter{0};
    return target.parent_path() / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                                   std::to_string(counter++) + extension);
}

namespace {

// The write itself; `mode`, when given, is set on the temporary before it takes the name.
Status write_atomically(const fs::path& file, std::string_view contents, std::optional<fs::perms> mode) {
    auto fail = [&](const std::string& what) {
        return Diagnostic::error(file.string(), 0, 0, "cannot write the file: " + what);
    };
    std::error_code ec;
    if (file.has_parent_path()) {
        fs::create_directories(file.parent_path(), ec);
        if (ec) return fail("cannot create folder '" + file.parent_path().string() + "': " + ec.message());
    }
    // Unique across threads and processes, so concurrent writers never share a temporary.
    const fs::path temp = temporary_path(file);
    std::FILE* out = std::fopen(temp.c_str(), "wb");
    if (!out) return fail(std::strerror(errno));
    if (mode && ::fchmod(::fileno(out), static_cast<mode_t>(*mode)) != 0) {
        const int error = errno;
        std::fclose(out);
        fs::remove(temp, ec);
        return fail(std::strerror(error));
    }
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

}  // namespace

Status write_file_atomically(const fs::path& file, std::string_view contents) {
    return write_atomically(file, contents, std::nullopt);
}

Status rewrite_file_atomically(const fs::path& file, std::string_view contents) {
    std::error_code ec;
    const fs::path real = fs::canonical(file, ec);
    if (ec) return Diagnostic::error(file.string(), 0, 0, "cannot write the file: " + ec.message());
    const fs::perms mode = fs::status(real, ec).permissions();
    if (ec) return Diagnostic::error(file.string(), 0, 0, "cannot write the file: " + ec.message());
    auto written = write_atomically(real, contents, mode & fs::perms::mask);
    if (!written && real != file) {
        Diagnostic error = written.error();
        error.file = file.string();
        error.message += " (it links to " + real.string() + ")";
        return error;
    }
    return written;
}

Status refuse_links_below(const fs::path& root, const fs::path& folder) {
    const fs::path relative = folder.lexically_relative(root);
    fs::path at = root;
    for (const fs::path& part : relative) {
        if (part == "." || part.empty()) continue;
        at /= part;
        std::error_code ec;
        const auto status = fs::symlink_status(at, ec);
        if (!fs::exists(status)) break;
        if (fs::is_symlink(status)) {
            const fs::path target = fs::read_symlink(at, ec);
            return Diagnostic::error(at.string(), 0, 0,
                                     "is a symbolic link (to " + target.string() + "): frames are written only inside '" +
                                         root.string() + "', not through a link out of it; remove the link");
        }
    }
    return ok_status();
}

namespace {

// The writer's PID in ".NAME.tmp-PID-N…", or 0 when the name is not one of ours.
long temporary_owner(const std::string& name) {
    if (name.empty() || name[0] != '.') return 0;
    const std::size_t tag = name.rfind(".tmp-");
    if (tag == std::string::npos) return 0;
    std::size_t at = tag + 5;
    long pid = 0;
    std::size_t digits = 0;
    while (at < name.size() && name[at] >= '0' && name[at] <= '9' && digits < 10) {
        pid = pid * 10 + (name[at++] - '0');
        ++digits;
    }
    if (digits == 0 || at >= name.size() || name[at] != '-') return 0;
    return pid;
}

bool process_runs(long pid) { return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM; }

}  // namespace

int remove_stale_temporaries(const fs::path& folder) {
    std::error_code ec;
    int removed = 0;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const long pid = temporary_owner(it->path().filename().string());
        if (pid <= 0 || process_runs(pid) || !it->is_regular_file(ec)) continue;
        std::error_code remove_ec;
        if (fs::remove(it->path(), remove_ec)) ++removed;
    }
    return removed;
}

Status write_new_folder(const std::filesystem::path& folder,
                        const std::vector<std::pair<std::filesystem::path, std::string>>& files, const std::string& what) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path parent = folder.parent_path().empty() ? fs::path(".") : folder.parent_path();
    const fs::path staging =
        parent / ("." + folder.filename().string() + ".new-" + std::to_string(std::random_device{}() % 1000000));
    for (const auto& [relative, text] : files) {
        if (auto written = write_file_atomically(staging / relative, text); !written) {
            fs::remove_all(staging, ec);
            return Diagnostic::error((folder / relative).string(), 0, 0, what + ": " + written.error().message);
        }
    }
    if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, folder.c_str(), RENAME_NOREPLACE) != 0) {
        const std::string why = std::strerror(errno);
        fs::remove_all(staging, ec);
        return Diagnostic::error(folder.string(), 0, 0, what + ": cannot create the folder: " + why);
    }
    return ok_status();
}

}  // namespace tamarin

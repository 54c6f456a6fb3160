#include "reload/plugin_shadow_copy.h"

#include "core/fd_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <bit>
#include <cerrno>
#include <cstdint>
#include <string>
#include <system_error>

namespace tamarin {
namespace {

namespace fs = std::filesystem;

std::string errno_message(int error) { return std::generic_category().message(error); }

}  // namespace

Expected<fs::path> make_shadow_copy(const fs::path& library, const fs::path& shadow_dir) {
    const std::string where = library.string();
    std::error_code ec;
    fs::create_directories(shadow_dir, ec);
    if (ec)
        return Diagnostic::error(where, 0, 0, "cannot create shadow folder " + shadow_dir.string() +
                                                  ": " + ec.message());

    // Reading through one descriptor: a linker that replaces the file meanwhile does not mix
    // two builds into the copy.
    UniqueFd source(::open(library.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK));
    if (source.get() < 0)
        return Diagnostic::error(where, 0, 0, "cannot read plugin: " + errno_message(errno));
    struct stat info {};
    if (::fstat(source.get(), &info) != 0 || !S_ISREG(info.st_mode))
        return Diagnostic::error(where, 0, 0, "cannot read plugin: not a regular file");

    static std::atomic<std::uint64_t> counter{0};
    const std::string suffix = "-" + std::to_string(::getpid()) + ".so";
    fs::path target;
    int target_fd = -1;
    // O_EXCL: a leftover of an earlier process with the same pid is never overwritten.
    for (int attempt = 0; attempt < 1000 && target_fd < 0; ++attempt) {
        target = shadow_dir / (library.stem().string() + "." + std::to_string(++counter) + suffix);
        target_fd = ::open(target.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0700);
        if (target_fd < 0 && errno != EEXIST)
            return Diagnostic::error(where, 0, 0, "cannot create shadow copy " + target.string() +
                                                      ": " + errno_message(errno));
    }
    if (target_fd < 0)
        return Diagnostic::error(where, 0, 0, "cannot create shadow copy in " + shadow_dir.string() +
                                                  ": every name is taken");
    UniqueFd copy(target_fd);

    auto fail = [&](const std::string& message) -> Diagnostic {
        std::error_code ignored;
        fs::remove(target, ignored);
        return Diagnostic::error(where, 0, 0, message);
    };
    char buffer[64 * 1024];  // on the stack: see ContentHash::of_file
    for (;;) {
        const ssize_t n = ::read(source.get(), buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return fail("cannot read plugin: " + errno_message(errno));
        if (n == 0) break;
        if (!write_all(copy.get(), buffer, static_cast<std::size_t>(n)))
            return fail("cannot write shadow copy " + target.string() + ": " + errno_message(errno));
    }
    if (!copy.close())
        return fail("cannot write shadow copy " + target.string() + ": " + errno_message(errno));
    // Checked on the copy, which is what will be loaded.
    if (!is_complete_elf(target))
        return fail("plugin is not a complete ELF file yet (still being written?)");
    return target;
}

}  // namespace tamarin

#include "reload/file_watcher.h"

#include "core/file_access.h"  // is_within

#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <system_error>
#include <utility>

#include "reload/content_hash.h"
#include "reload/editor_noise.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Folder watches only: a watch on a file is lost when an editor renames a new file over it.
// IN_CLOSE_WRITE, not IN_MODIFY: a file is looked at once its writer is done, not mid-write.
// IN_ATTRIB catches touch and chmod, which the content hash then filters out.
constexpr std::uint32_t watched_events = IN_CLOSE_WRITE | IN_MOVED_FROM | IN_MOVED_TO | IN_CREATE |
                                         IN_DELETE | IN_DELETE_SELF | IN_MOVE_SELF | IN_ATTRIB;


std::string errno_message(int error) { return std::generic_category().message(error); }

}  // namespace

Expected<FileWatcher> FileWatcher::create(const fs::path& root) {
    return create(root, FileWatcherOptions{});
}

Expected<FileWatcher> FileWatcher::create(const fs::path& root, FileWatcherOptions options) {
    std::error_code ec;
    fs::path folder = fs::absolute(root, ec);
    if (ec) return Diagnostic::error(root.string(), 0, 0, "cannot watch folder: " + ec.message());
    folder = folder.lexically_normal();
    if (!folder.has_filename() && folder.has_relative_path()) folder = folder.parent_path();

    const fs::file_status status = fs::status(folder, ec);
    if (!fs::exists(status))
        return Diagnostic::error(folder.string(), 0, 0, "cannot watch folder: it does not exist");
    if (!fs::is_directory(status))
        return Diagnostic::error(folder.string(), 0, 0, "cannot watch folder: it is not a folder");

    FileWatcher watcher;
    watcher.m_root = folder;
    watcher.m_options.settle = std::max(options.settle, std::chrono::milliseconds(0));
    watcher.m_options.settle_limit = std::max(options.settle_limit, watcher.m_options.settle);
    watcher.m_fd = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    if (watcher.m_fd < 0) {
        const int error = errno;
        return Diagnostic::error(folder.string(), 0, 0,
                                 error == EMFILE
                                     ? "cannot watch folder: the inotify instance limit is reached "
                                       "(raise fs.inotify.max_user_instances)"
                                     : "cannot watch folder: inotify_init1: " + errno_message(error));
    }
    watcher.add_tree(folder);
    if (watcher.m_root_wd < 0 || watcher.m_hit_limit) {
        for (const Diagnostic& problem : watcher.m_problems)
            if (problem.severity == Severity::error) return problem;
        return Diagnostic::error(folder.string(), 0, 0, "cannot watch folder: it disappeared");
    }
    // The baseline: what is there now is not a change.
    for (const fs::path& file : watcher.m_dirty)
        if (auto hash = ContentHash::of_file(file)) watcher.m_hashes.emplace(file, *hash);
    watcher.m_dirty.clear();
    return watcher;
}

FileWatcher::FileWatcher(FileWatcher&& other) noexcept
    : m_fd(std::exchange(other.m_fd, -1)),
      m_root_wd(std::exchange(other.m_root_wd, -1)),
      m_root_lost(other.m_root_lost),
      m_hit_limit(other.m_hit_limit),
      m_rescan(other.m_rescan),
      m_root(std::move(other.m_root)),
      m_options(other.m_options),
      m_folders(std::move(other.m_folders)),
      m_hashes(std::move(other.m_hashes)),
      m_dirty(std::move(other.m_dirty)),
      m_problems(std::move(other.m_problems)) {}

FileWatcher& FileWatcher::operator=(FileWatcher&& other) noexcept {
    if (this != &other) {
        close_fd();
        m_fd = std::exchange(other.m_fd, -1);
        m_root_wd = std::exchange(other.m_root_wd, -1);
        m_root_lost = other.m_root_lost;
        m_hit_limit = other.m_hit_limit;
        m_rescan = other.m_rescan;
        m_root = std::move(other.m_root);
        m_options = other.m_options;
        m_folders = std::move(other.m_folders);
        m_hashes = std::move(other.m_hashes);
        m_dirty = std::move(other.m_dirty);
        m_problems = std::move(other.m_problems);
    }
    return *this;
}

FileWatcher::~FileWatcher() { close_fd(); }

void FileWatcher::close_fd() {
    // Closing the inotify instance removes all of its watches.
    if (m_fd >= 0) ::close(m_fd);
    m_fd = -1;
}

std::vector<fs::path> FileWatcher::wait(std::chrono::milliseconds timeout) {
    if (m_fd < 0) return {};
    const auto deadline = Clock::now() + std::max(timeout, std::chrono::milliseconds(0));
    for (;;) {
        const auto now = Clock::now();
        // Rounded up: a round of 0 ms would spin through the last fraction of a millisecond.
        auto remaining = std::chrono::ceil<std::chrono::milliseconds>(
            std::max(deadline - now, Clock::duration::zero()));
        // A lost root has no watch to wake us when it returns: look for it now and then.
        if (m_root_lost) remaining = std::min(remaining, std::chrono::milliseconds(250));
        std::vector<fs::path> changes = round(remaining);
        if (!changes.empty() || Clock::now() >= deadline) return changes;
    }
}

std::vector<fs::path> FileWatcher::poll() {
    if (m_fd < 0) return {};
    return round(std::chrono::milliseconds(0));
}

bool FileWatcher::read_queued() {
    if (m_fd < 0) return false;
    try_reattach_root();
    if (!wait_readable(std::chrono::nanoseconds(0))) return false;
    read_events();
    return true;
}

std::vector<fs::path> FileWatcher::take_changes() {
    if (m_fd < 0) return {};
    if (m_rescan) rescan();
    return resolve_dirty();
}

std::vector<fs::path> FileWatcher::round(std::chrono::milliseconds timeout) {
    try_reattach_root();
    if (wait_readable(m_dirty.empty() ? std::chrono::nanoseconds(timeout)
                                      : std::chrono::nanoseconds(0))) {
        read_events();
        // Settle: keep reading until the events stop for `settle`, but never past the limit.
        const auto limit = Clock::now() + m_options.settle_limit;
        for (;;) {
            const auto now = Clock::now();
            if (now >= limit) break;
            const auto quiet = std::min<Clock::duration>(m_options.settle, limit - now);
            if (!wait_readable(quiet)) break;
            read_events();
        }
    }
    if (m_rescan) rescan();
    return resolve_dirty();
}

bool FileWatcher::wait_readable(std::chrono::nanoseconds timeout) {
    const auto deadline = Clock::now() + timeout;
    for (;;) {
        const auto left = std::chrono::duration_cast<std::chrono::nanoseconds>(
            std::max(deadline - Clock::now(), Clock::duration::zero()));
        const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(left);
        timespec wait_for{};
        wait_for.tv_sec = static_cast<time_t>(seconds.count());
        wait_for.tv_nsec = static_cast<long>((left - seconds).count());
        pollfd watched{m_fd, POLLIN, 0};
        const int ready = ::ppoll(&watched, 1, &wait_for, nullptr);
        if (ready > 0) return (watched.revents & POLLIN) != 0;
        if (ready == 0 || errno != EINTR) return false;
    }
}

void FileWatcher::read_events() {
    alignas(inotify_event) char buffer[64 * 1024];
    for (;;) {
        const ssize_t size = ::read(m_fd, buffer, sizeof buffer);
        if (size < 0) {
            const int error = errno;
            if (error == EINTR) continue;
            if (error != EAGAIN && error != EWOULDBLOCK)
                m_problems.add(Diagnostic::error(m_root.string(), 0, 0,
                                                 "reading inotify events: " + errno_message(error)));
            return;
        }
        if (size == 0) return;
        const auto end = static_cast<std::size_t>(size);
        for (std::size_t offset = 0; offset + sizeof(inotify_event) <= end;) {
            const auto* event = reinterpret_cast<const inotify_event*>(buffer + offset);
            handle_event(event->wd, event->mask, event->len > 0 ? event->name : nullptr);
            offset += sizeof(inotify_event) + event->len;
        }
    }
}

void FileWatcher::handle_event(int wd, std::uint32_t mask, const char* name) {
    if (mask & IN_Q_OVERFLOW) {
        m_rescan = true;
        return;
    }
    const auto folder = m_folders.find(wd);
    if (folder == m_folders.end()) return;  // a watch we already dropped
    if (mask & IN_IGNORED) {
        // The kernel dropped the watch (its folder is gone); for the root that means everything.
        const bool root = wd == m_root_wd;
        m_folders.erase(folder);
        if (root) lose_root("watched folder was removed; waiting for it to come back");
        return;
    }
    if (name == nullptr || *name == '\0') {
        // About the folder itself. Below the root, the parent's event already told us.
        if (wd == m_root_wd && (mask & (IN_DELETE_SELF | IN_MOVE_SELF | IN_UNMOUNT)))
            lose_root(mask & IN_MOVE_SELF ? "watched folder was moved away; waiting for it to come back"
                                          : "watched folder was removed; waiting for it to come back");
        else if (mask & IN_UNMOUNT) {
            const fs::path mount_point = folder->second;
            remove_tree(mount_point);
            add_tree(mount_point);
        }
        return;
    }
    const fs::path path = folder->second / name;
    if (mask & IN_ISDIR) {
        if (mask & (IN_CREATE | IN_MOVED_TO))
            add_tree(path);
        else if (mask & (IN_DELETE | IN_MOVED_FROM))
            remove_tree(path);
        return;
    }
    if (!is_editor_noise(name)) m_dirty.insert(path);
}

std::vector<fs::path> FileWatcher::resolve_dirty() {
    std::vector<fs::path> changed;
    for (const fs::path& file : m_dirty) {
        const std::optional<std::uint64_t> hash = ContentHash::of_file(file);
        const auto known = m_hashes.find(file);
        if (hash) {
            if (known == m_hashes.end()) {
                m_hashes.emplace(file, *hash);
                changed.push_back(file);
            } else if (known->second != *hash) {
                known->second = *hash;
                changed.push_back(file);
            }
        } else if (known != m_hashes.end()) {
            // Gone (or unreadable): reported, so that the consumer keeps its last good state.
            m_hashes.erase(known);
            changed.push_back(file);
        }
        // Neither known nor there: a temporary that came and went within the burst.
    }
    m_dirty.clear();
    return changed;  // std::set order: sorted, no duplicates
}

void FileWatcher::add_tree(const fs::path& folder) {
    if (folder != m_root && is_skipped_folder(folder.filename().native())) return;
    // Watch first, then scan: a file created in between is seen twice, never missed.
    if (!add_watch(folder)) return;
    std::error_code ec;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        std::error_code type_ec;
        const fs::file_type type = it->symlink_status(type_ec).type();
        const fs::path& entry = it->path();
        if (type == fs::file_type::directory)
            add_tree(entry);
        else if (!is_editor_noise(entry.filename().native()))
            m_dirty.insert(entry);
    }
}

bool FileWatcher::add_watch(const fs::path& folder) {
    const bool root = folder == m_root;
    // Only the root may be reached through a symlink; below it, a symlinked folder is not ours.
    const std::uint32_t mask =
        watched_events | IN_ONLYDIR | IN_EXCL_UNLINK | (root ? 0u : IN_DONT_FOLLOW);
    const int wd = ::inotify_add_watch(m_fd, folder.c_str(), mask);
    if (wd < 0) {
        const int error = errno;
        if ((error == ENOENT || error == ENOTDIR) && !root) return false;  // gone already
        if (error == ENOSPC) {
            m_hit_limit = true;
            m_problems.add(Diagnostic::error(folder.string(), 0, 0,
                                             "cannot watch folder: the inotify watch limit is reached "
                                             "(raise fs.inotify.max_user_watches)"));
        } else {
            m_problems.add(Diagnostic::error(folder.string(), 0, 0,
                                             "cannot watch folder: " + errno_message(error)));
        }
        return false;
    }
    m_folders[wd] = folder;
    if (root) m_root_wd = wd;
    return true;
}

void FileWatcher::remove_tree(const fs::path& folder) {
    for (auto it = m_folders.begin(); it != m_folders.end();) {
        if (it->first != m_root_wd && is_within(it->second, folder)) {
            // A folder moved out of the tree keeps its watch and would keep reporting.
            ::inotify_rm_watch(m_fd, it->first);
            it = m_folders.erase(it);
        } else {
            ++it;
        }
    }
    mark_known_dirty(folder);
}

void FileWatcher::mark_known_dirty(const fs::path& folder) {
    // Paths compare element by element, so everything below `folder` follows it contiguously.
    for (auto it = m_hashes.lower_bound(folder); it != m_hashes.end() && is_within(it->first, folder);
         ++it)
        m_dirty.insert(it->first);
}

void FileWatcher::lose_root(const char* why) {
    if (m_root_lost) return;
    m_root_lost = true;
    for (const auto& [wd, folder] : m_folders) ::inotify_rm_watch(m_fd, wd);
    m_folders.clear();
    m_root_wd = -1;
    mark_known_dirty(m_root);
    m_problems.add(Diagnostic::error(m_root.string(), 0, 0, why));
}

void FileWatcher::try_reattach_root() {
    if (!m_root_lost) return;
    std::error_code ec;
    if (!fs::is_directory(m_root, ec)) return;
    m_root_lost = false;
    add_tree(m_root);  // every file in it is dirty: the ones that came back are reported
    if (m_root_wd < 0) m_root_lost = true;
}

void FileWatcher::rescan() {
    m_rescan = false;
    m_problems.add(Diagnostic::warning(m_root.string(), 0, 0,
                                       "inotify event queue overflowed; rescanned the folder"));
    // Events were lost, including IN_IGNORED: drop watches whose folder is gone, then rewatch
    // (adding a watch that exists returns it) and rehash everything.
    for (auto it = m_folders.begin(); it != m_folders.end();) {
        std::error_code ec;
        if (it->first != m_root_wd && !fs::is_directory(fs::symlink_status(it->second, ec))) {
            ::inotify_rm_watch(m_fd, it->first);
            it = m_folders.erase(it);
        } else {
            ++it;
        }
    }
    mark_known_dirty(m_root);
    if (!m_root_lost) add_tree(m_root);
}

std::optional<std::uint64_t> FileWatcher::content_hash(const fs::path& file) const {
    const fs::path key = (file.is_absolute() ? file : m_root / file).lexically_normal();
    const auto known = m_hashes.find(key);
    if (known == m_hashes.end()) return std::nullopt;
    return known->second;
}

Diagnostics FileWatcher::take_problems() { return std::exchange(m_problems, Diagnostics{}); }

}  // namespace tamarin

// Watches a folder tree with inotify and reports the files whose bytes changed. No polling: the
// kernel queues events on fd(), which a window loop can poll() together with its display
// connection. Every save style is seen, including "write a temporary and rename it over" that
// mtime pollers miss, and bursts are coalesced into one change set.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "core/expected.h"

namespace tamarin {

struct FileWatcherOptions {
    // A burst ends after this much quiet, so that 100 saves in a row become one change set…
    std::chrono::milliseconds settle{5};
    // …but an endless stream of events never delays a report longer than this.
    std::chrono::milliseconds settle_limit{200};
};

class FileWatcher {
public:
    // Watches `root` and every folder below it (except .git .hg .svn), and hashes every file
    // found so that later changes can be compared. Folders created later are watched as they
    // appear. Reported paths are `root` made absolute and normalized, then the names below it
    // (symlinks in `root` are not resolved). Fails with a Diagnostic naming the folder when it
    // is missing, not a folder, or the inotify limits are reached.
    static Expected<FileWatcher> create(const std::filesystem::path& root);
    static Expected<FileWatcher> create(const std::filesystem::path& root,
                                        FileWatcherOptions options);

    FileWatcher(FileWatcher&& other) noexcept;
    FileWatcher& operator=(FileWatcher&& other) noexcept;
    FileWatcher(const FileWatcher&) = delete;
    FileWatcher& operator=(const FileWatcher&) = delete;
    ~FileWatcher();

    // Readable when events are queued; -1 after a move.
    int fd() const { return m_fd; }
    const std::filesystem::path& root() const { return m_root; }

    // Waits up to `timeout` for a non-empty change set and returns it: absolute file paths,
    // sorted, without duplicates. A file is in it when its bytes differ from the last ones seen,
    // when it appeared, or when it is gone (deleted, renamed away, unreadable). Editor noise (see
    // editor_noise.h) is never reported. Returns an empty set when the time runs out.
    std::vector<std::filesystem::path> wait(std::chrono::milliseconds timeout);
    // What is queued now, without waiting for new events (but a burst that has started is
    // allowed to settle, at most settle_limit). Call it when fd() is readable.
    std::vector<std::filesystem::path> poll();

    // The two halves of a round without the settle window, for a caller that waits for the
    // quiet itself (on several watchers, while it does other work). read_queued() reads the
    // events queued now, without waiting, and says whether there were any; take_changes() then
    // hashes the files they named and returns the change set as wait() would (possibly empty).
    bool read_queued();
    std::vector<std::filesystem::path> take_changes();

    // The hash of the bytes last seen in `file` (absolute, or relative to root()); nullopt when
    // it is not a known file.
    std::optional<std::uint64_t> content_hash(const std::filesystem::path& file) const;
    std::size_t file_count() const { return m_hashes.size(); }
    std::size_t folder_count() const { return m_folders.size(); }
    // The root is gone: nothing wakes fd() when it returns, so call wait() or poll() now and
    // then (wait() itself looks every 250 ms).
    bool root_lost() const { return m_root_lost; }

    // Problems met while running: a folder that could not be watched, a lost root, an event
    // queue overflow (after which everything is rescanned). Cleared by the call.
    Diagnostics take_problems();

private:
    FileWatcher() = default;
    void close_fd();

    // One round: wait for the fd up to `timeout`, then read until the burst settles and hash what
    // the events named.
    std::vector<std::filesystem::path> round(std::chrono::milliseconds timeout);
    bool wait_readable(std::chrono::nanoseconds timeout);
    void read_events();
    void handle_event(int wd, std::uint32_t mask, const char* name);
    std::vector<std::filesystem::path> resolve_dirty();

    // Watches `folder` and everything below it, marking every file in it dirty: files created
    // before the watch existed are found by the scan, later ones by their events.
    void add_tree(const std::filesystem::path& folder);
    bool add_watch(const std::filesystem::path& folder);
    // A folder left the tree: its watches go, its known files are dirty (and will be reported
    // as gone).
    void remove_tree(const std::filesystem::path& folder);
    void mark_known_dirty(const std::filesystem::path& folder);
    void lose_root(const char* why);
    void try_reattach_root();
    void rescan();

    int m_fd = -1;
    int m_root_wd = -1;
    bool m_root_lost = false;
    bool m_hit_limit = false;
    bool m_rescan = false;  // the kernel's queue overflowed: events were lost
    std::filesystem::path m_root;
    FileWatcherOptions m_options;
    std::map<int, std::filesystem::path> m_folders;        // watch descriptor -> folder
    std::map<std::filesystem::path, std::uint64_t> m_hashes;  // known file -> content hash
    std::set<std::filesystem::path> m_dirty;              // named by events, not yet hashed
    Diagnostics m_problems;
};

}  // namespace tamarin

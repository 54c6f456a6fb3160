// The window's bridge from the file watchers to its event loop: a thread blocks on the watcher
// descriptors (and the stop signal) and wakes the window's event wait when one is readable. Then
// it waits for the main thread to say it has read them, so a descriptor that stays readable until
// then does not make it spin. All GL and all reloading stay on the main thread.
#pragma once

#include <atomic>
#include <thread>
#include <vector>

#include "platform/gl_backend.h"

namespace tamarin {

class WatchWaker {
public:
    WatchWaker(std::vector<int> fds, GlBackend& window);
    ~WatchWaker();
    WatchWaker(const WatchWaker&) = delete;
    WatchWaker& operator=(const WatchWaker&) = delete;

    // Main thread: true when a descriptor was readable; then call done() once it is handled.
    bool take() { return m_pending.exchange(false); }
    void done() { signal(m_done); }
    // How long the thread may block before waking anyway (a lost watched folder); -1 = forever.
    void set_interval(int milliseconds) { m_interval = milliseconds; }

private:
    static void signal(int fd);
    // Blocks until `fd` is readable (and reads it) or m_quit is; false for quit.
    bool wait_for(int fd);
    void run();

    std::vector<int> m_fds;
    GlBackend& m_window;
    int m_done, m_quit;
    std::atomic<bool> m_pending{false};
    std::atomic<int> m_interval{-1};
    std::thread m_thread;
};

}  // namespace tamarin

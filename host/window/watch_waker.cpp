#include "window/watch_waker.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>

namespace tamarin {

WatchWaker::WatchWaker(std::vector<int> fds, GlBackend& window)
    : m_fds(std::move(fds)), m_window(window), m_done(::eventfd(0, EFD_CLOEXEC)), m_quit(::eventfd(0, EFD_CLOEXEC)) {
    if (m_done >= 0 && m_quit >= 0) m_thread = std::thread([this] { run(); });
}

WatchWaker::~WatchWaker() {
    signal(m_quit);
    if (m_thread.joinable()) m_thread.join();
    for (int fd : {m_done, m_quit})
        if (fd >= 0) ::close(fd);
}

void WatchWaker::signal(int fd) {
    const std::uint64_t one = 1;
    if (fd >= 0) [[maybe_unused]] const ssize_t ignored = ::write(fd, &one, sizeof one);
}

bool WatchWaker::wait_for(int fd) {
    pollfd fds[2] = {{fd, POLLIN, 0}, {m_quit, POLLIN, 0}};
    while (::poll(fds, 2, -1) < 0 && errno == EINTR) {}
    if (fds[1].revents != 0) return false;
    std::uint64_t count = 0;
    [[maybe_unused]] const ssize_t ignored = ::read(fd, &count, sizeof count);
    return true;
}

void WatchWaker::run() {
    std::vector<pollfd> fds;
    for (int fd : m_fds) fds.push_back({fd, POLLIN, 0});
    fds.push_back({m_quit, POLLIN, 0});
    for (;;) {
        const int ready = ::poll(fds.data(), fds.size(), m_interval.load());
        if (ready < 0 && errno == EINTR) continue;
        if (fds.back().revents != 0) return;
        m_pending = true;
        m_window.post_empty_event();
        if (!wait_for(m_done)) return;
    }
}

}  // namespace tamarin

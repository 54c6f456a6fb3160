// File descriptors written the POSIX way, in one place: a move-only owner that closes, and the
// write loop that goes on after EINTR and short writes (the watchdog's report pipe, the plugin
// shadow copy, the image writer).
#pragma once

#include <cstddef>
#include <utility>

namespace tamarin {

class UniqueFd {
public:
    UniqueFd() = default;
    explicit UniqueFd(int fd) : m_fd(fd) {}
    UniqueFd(UniqueFd&& other) noexcept : m_fd(std::exchange(other.m_fd, -1)) {}
    UniqueFd& operator=(UniqueFd&& other) noexcept;
    UniqueFd(const UniqueFd&) = delete;
    UniqueFd& operator=(const UniqueFd&) = delete;
    ~UniqueFd() { reset(); }

    int get() const { return m_fd; }
    explicit operator bool() const { return m_fd >= 0; }
    void reset();
    // Closes now and says whether close() succeeded (a failed close may mean a failed write;
    // errno says why).
    bool close();

private:
    int m_fd = -1;
};

// Writes all `size` bytes, again after EINTR and after short writes. False on failure, with
// errno set (ENOSPC when write() wrote nothing without saying why).
bool write_all(int fd, const void* bytes, std::size_t size);

}  // namespace tamarin

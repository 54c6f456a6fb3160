#include "reload/content_hash.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

namespace tamarin {

void ContentHash::update(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    std::uint64_t h = m_value;
    for (std::size_t i = 0; i < size; ++i) {
        h ^= bytes[i];
        h *= prime;
    }
    m_value = h;
}

std::uint64_t ContentHash::of(std::string_view bytes) {
    ContentHash hash;
    hash.update(bytes.data(), bytes.size());
    return hash.value();
}

std::optional<std::uint64_t> ContentHash::of_file(const std::filesystem::path& file) {
    // O_NONBLOCK: opening a FIFO for reading must not wait for a writer.
    const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
    if (fd < 0) return std::nullopt;
    std::optional<std::uint64_t> result;
    struct stat info {};
    if (::fstat(fd, &info) == 0 && S_ISREG(info.st_mode)) {
        ContentHash hash;
        // On the stack, not thread_local: a thread_local array is in every thread's static TLS,
        // which each thread (llvmpipe's, the encoders') allocates and zeroes when it starts.
        unsigned char buffer[64 * 1024];
        for (;;) {
            const ssize_t n = ::read(fd, buffer, sizeof buffer);
            if (n > 0) {
                hash.update(buffer, static_cast<std::size_t>(n));
            } else if (n == 0) {
                result = hash.value();
                break;
            } else if (errno != EINTR) {
                break;
            }
        }
    }
    ::close(fd);
    return result;
}

}  // namespace tamarin

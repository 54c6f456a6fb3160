#include "core/elf_file.h"

#include <elf.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cstdint>

namespace tamarin {
namespace {

namespace fs = std::filesystem;

struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
    int get() const { return fd; }
};

bool read_at(int fd, void* out, std::size_t size, std::uint64_t offset) {
    auto* bytes = static_cast<char*>(out);
    while (size > 0) {
        const ssize_t n = ::pread(fd, bytes, size, static_cast<off_t>(offset));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        bytes += n;
        size -= static_cast<std::size_t>(n);
        offset += static_cast<std::uint64_t>(n);
    }
    return true;
}

// [offset, offset + count * entry) lies inside a file of `size` bytes, without overflow.
bool fits(std::uint64_t offset, std::uint64_t count, std::uint64_t entry, std::uint64_t size) {
    if (offset > size) return false;
    if (entry == 0 || count == 0) return true;
    return count <= (size - offset) / entry;
}

template <class Ehdr, class Phdr, class Shdr>
bool covers_tables(int fd, std::uint64_t size) {
    Ehdr header{};
    if (!read_at(fd, &header, sizeof header, 0)) return false;
    if (header.e_ehsize < sizeof(Ehdr)) return false;
    if (header.e_phnum > 0) {
        if (header.e_phentsize < sizeof(Phdr)) return false;
        if (!fits(header.e_phoff, header.e_phnum, header.e_phentsize, size)) return false;
        for (std::uint64_t i = 0; i < header.e_phnum; ++i) {
            Phdr segment{};
            if (!read_at(fd, &segment, sizeof segment, header.e_phoff + i * header.e_phentsize))
                return false;
            if (!fits(segment.p_offset, segment.p_filesz, 1, size)) return false;
        }
    }
    if (header.e_shoff == 0) return header.e_phnum > 0;  // no sections: the segments must do
    if (header.e_shentsize < sizeof(Shdr)) return false;
    std::uint64_t sections = header.e_shnum;
    if (sections == 0) {
        // More than 0xff00 sections: the count is in section 0's sh_size.
        Shdr first{};
        if (!read_at(fd, &first, sizeof first, header.e_shoff)) return false;
        sections = first.sh_size;
    }
    return fits(header.e_shoff, sections, header.e_shentsize, size);
}

}  // namespace

bool is_complete_elf(const fs::path& file) {
    const int raw = ::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
    if (raw < 0) return false;
    const Closer fd{raw};
    struct stat info {};
    if (::fstat(fd.get(), &info) != 0 || !S_ISREG(info.st_mode)) return false;
    const auto size = static_cast<std::uint64_t>(info.st_size);
    unsigned char ident[EI_NIDENT] = {};
    if (!read_at(fd.get(), ident, sizeof ident, 0)) return false;
    if (ident[EI_MAG0] != ELFMAG0 || ident[EI_MAG1] != ELFMAG1 || ident[EI_MAG2] != ELFMAG2 ||
        ident[EI_MAG3] != ELFMAG3)
        return false;
    // A foreign byte order could not be loaded anyway, and its fields would read wrong.
    const unsigned char native =
        std::endian::native == std::endian::little ? ELFDATA2LSB : ELFDATA2MSB;
    if (ident[EI_DATA] != native) return false;
    if (ident[EI_CLASS] == ELFCLASS64)
        return covers_tables<Elf64_Ehdr, Elf64_Phdr, Elf64_Shdr>(fd.get(), size);
    if (ident[EI_CLASS] == ELFCLASS32)
        return covers_tables<Elf32_Ehdr, Elf32_Phdr, Elf32_Shdr>(fd.get(), size);
    return false;
}

}  // namespace tamarin

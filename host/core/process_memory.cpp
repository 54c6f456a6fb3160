#include "core/process_memory.h"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace tamarin {

std::size_t resident_kib(int pid) {
    const std::string file = pid > 0 ? "/proc/" + std::to_string(pid) + "/statm" : "/proc/self/statm";
    std::FILE* statm = std::fopen(file.c_str(), "r");
    if (!statm) return 0;
    std::size_t size_pages = 0, resident_pages = 0;
    if (std::fscanf(statm, "%zu %zu", &size_pages, &resident_pages) != 2) resident_pages = 0;
    std::fclose(statm);
    return resident_pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE)) / 1024;
}

}  // namespace tamarin

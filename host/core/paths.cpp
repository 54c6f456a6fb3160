#include "core/paths.h"

#include <algorithm>
#include <cstdlib>

namespace tamarin {

std::vector<std::filesystem::path> split_path_list(std::string_view list) {
    std::vector<std::filesystem::path> dirs;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t end = std::min(list.find(':', start), list.size());
        if (end > start) dirs.emplace_back(list.substr(start, end - start));
        start = end + 1;
    }
    return dirs;
}

std::vector<std::filesystem::path> path_list_from_env(const char* name) {
    const char* value = std::getenv(name);
    return value ? split_path_list(value) : std::vector<std::filesystem::path>{};
}

}  // namespace tamarin

#include "manifest/suite_file.h"

#include "manifest/toml_reader.h"

namespace tamarin {

namespace fs = std::filesystem;

Expected<std::vector<fs::path>> read_suite_file(const fs::path& file) {
    const std::string name = file.string();
    auto parsed = read_small_toml_file(file, "--suite");
    if (!parsed) return parsed.error();
    const toml::table& document = *parsed;
    std::vector<fs::path> folders;
    for (const auto& [key, value] : document) {
        const auto at = key.source().begin;
        if (key.str() != "workspaces")
            return Diagnostic::error(name, static_cast<int>(at.line), static_cast<int>(at.column),
                                     "unknown key '" + std::string(key.str()) +
                                         "': a suite file has one key, workspaces = [\"folder\", …]");
        const toml::array* list = value.as_array();
        if (!list || list->empty())
            return Diagnostic::error(name, static_cast<int>(at.line), static_cast<int>(at.column),
                                     "workspaces: expected a non-empty array of folder names");
        for (const toml::node& entry : *list) {
            const auto* folder = entry.as_string();
            if (!folder || folder->get().empty())
                return Diagnostic::error(name, static_cast<int>(entry.source().begin.line),
                                         static_cast<int>(entry.source().begin.column),
                                         "workspaces: expected a folder name (a string)");
            const fs::path path(folder->get());
            folders.push_back(path.is_absolute() ? path : file.parent_path() / path);
        }
    }
    if (folders.empty()) return Diagnostic::error(name, 0, 0, "--suite: expected workspaces = [\"folder\", …]");
    return folders;
}

}  // namespace tamarin

// A texture's list of files, one per mip level (`levels`) or per volume slice (`slices`):
// written out as an array, or as a pattern whose '*' is the number (manifest/numbered_files.h).
#include <filesystem>
#include <system_error>

#include "manifest/manifest_reader.h"
#include "manifest/numbered_files.h"
#include "manifest/path_guard.h"

namespace tamarin {

namespace fs = std::filesystem;

std::optional<std::vector<fs::path>> ManifestReader::read_numbered_files(const toml::node& node, std::string_view key,
                                                                         int first, std::size_t most) {
    const std::string name(key);
    if (const auto* list = node.as_array()) {
        if (list->empty() || list->size() > most) {
            error(node, "'" + name + "' must list 1 to " + std::to_string(most) + " image paths, got " +
                            std::to_string(list->size()));
            return std::nullopt;
        }
        std::vector<fs::path> files;
        for (const auto& entry : *list)
            if (auto path = existing_asset(entry, key)) files.push_back(std::move(*path));
        if (files.size() != list->size()) return std::nullopt;
        return files;
    }
    const auto text = string_value(node, key);
    if (!text) return std::nullopt;
    const std::size_t star = text->find('*');
    if (star == std::string::npos || text->find('*', star + 1) != std::string::npos ||
        text->find('/', star) != std::string::npos) {
        error(node, "'" + name + "' must be an array of image paths or a pattern with one '*' in the file name "
                    "(\"wood_*.png\"), got '" + *text + "'");
        return std::nullopt;
    }
    const SourceLocation where = location(pos_of(node.source()));
    const fs::path written(*text);
    const std::string folder_text = written.parent_path().string();
    auto folder = resolve_asset(m_root, m_assets, folder_text.empty() ? "." : folder_text, where);
    if (!folder) {
        m_errors.push_back(folder.error());
        return std::nullopt;
    }
    std::error_code ec;
    if (!fs::is_directory(*folder, ec)) {
        error(node, "'" + name + "' folder '" + folder_text + "' does not exist");
        return std::nullopt;
    }
    std::vector<std::string> names;
    for (fs::directory_iterator it(*folder, ec), end; !ec && it != end; it.increment(ec))
        if (it->is_regular_file(ec) || it->is_symlink(ec)) names.push_back(it->path().filename().string());
    auto matched = match_numbered_files(names, written.filename().string(), first, most, "'" + name + "' pattern '" + *text + "'");
    if (!matched) {
        error(node, matched.error().message);
        return std::nullopt;
    }
    const std::string prefix = folder_text.empty() ? "" : folder_text + "/";
    std::vector<fs::path> files;
    for (const auto& file : *matched) {
        // Each file as if written out: the same confinement (one symlinked out is refused).
        auto path = resolve_asset(m_root, m_assets, prefix + file, where);
        if (!path) {
            m_errors.push_back(path.error());
            return std::nullopt;
        }
        files.push_back(std::move(*path));
    }
    return files;
}

}  // namespace tamarin

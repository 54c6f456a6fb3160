#include "plugin/plugin_registry.h"

#include <algorithm>
#include <set>

#include "core/data_dirs.h"
#include "core/paths.h"

namespace tamarin {

namespace fs = std::filesystem;

PluginRegistry::PluginRegistry(std::vector<fs::path> search_path, PluginLogSink log)
    : m_search_path(std::move(search_path)), m_log(std::move(log)) {}

std::vector<fs::path> PluginRegistry::default_search_path() {
    std::vector<fs::path> path{builtin_plugin_dir()};
    for (auto& dir : path_list_from_env("TAMARIN_PLUGIN_PATH")) path.push_back(std::move(dir));
    return path;
}

Expected<std::shared_ptr<PluginLibrary>> PluginRegistry::load(const std::string& name) {
    if (auto it = m_loaded.find(name); it != m_loaded.end()) return it->second;
    std::string searched;
    for (const auto& dir : m_search_path) {
        const fs::path file = dir / (name + ".so");
        std::error_code ec;
        if (fs::is_regular_file(file, ec)) {
            auto library = PluginLibrary::open(file, name, m_log);
            if (!library) return library.error();
            m_loaded[name] = *library;
            return library;
        }
        searched += (searched.empty() ? "" : ", ") + dir.string();
    }
    std::string known;
    for (const auto& n : available()) known += (known.empty() ? "" : ", ") + n;
    return Diagnostic::error("plugin '" + name + "' not found (searched " + searched +
                             "; available: " + (known.empty() ? "none" : known) + ")");
}

void PluginRegistry::adopt(const std::string& name, std::shared_ptr<PluginLibrary> library) {
    m_loaded[name] = std::move(library);
}

std::vector<fs::path> PluginRegistry::find_all(const std::string& name) const {
    std::vector<fs::path> files;
    for (const auto& dir : m_search_path) {
        const fs::path file = dir / (name + ".so");
        std::error_code ec;
        if (fs::is_regular_file(file, ec) &&
            std::none_of(files.begin(), files.end(), [&](const fs::path& f) { return fs::equivalent(f, file, ec); }))
            files.push_back(file);
    }
    return files;
}

std::vector<std::string> PluginRegistry::available() const {
    std::set<std::string> names;
    for (const auto& dir : m_search_path) {
        std::error_code ec;
        for (const auto& entry : fs::directory_iterator(dir, ec))
            if (entry.path().extension() == ".so") names.insert(entry.path().stem().string());
    }
    return {names.begin(), names.end()};
}

}  // namespace tamarin

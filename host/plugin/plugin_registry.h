// Finds plugins by name on the plugin path: the build's plugin folder, then each folder of
// $TAMARIN_PLUGIN_PATH (colon-separated). A folder given on the command line comes first.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "plugin/plugin_library.h"

namespace tamarin {

class PluginRegistry {
public:
    PluginRegistry(std::vector<std::filesystem::path> search_path, PluginLogSink log);

    // The build's plugin folder, then $TAMARIN_PLUGIN_PATH.
    static std::vector<std::filesystem::path> default_search_path();

    // The first folder's `<name>.so`: the file load() opens, and hot reload watches.
    std::optional<std::filesystem::path> find(const std::string& name) const;
    // Loads `<name>.so` from the first folder that has it; loaded libraries are cached.
    Expected<std::shared_ptr<PluginLibrary>> load(const std::string& name);

    // Hot reload: from now on load(name) returns `library` (a rebuilt plugin, opened from a
    // shadow copy). Whoever holds the previous library keeps it until they let go.
    void adopt(const std::string& name, std::shared_ptr<PluginLibrary> library);

    // Every `<name>.so` on the path, in search order: the first is the one load() uses.
    std::vector<std::filesystem::path> find_all(const std::string& name) const;

    // Names of every plugin file on the path, sorted, without loading them.
    std::vector<std::string> available() const;
    const std::vector<std::filesystem::path>& search_path() const { return m_search_path; }

private:
    std::vector<std::filesystem::path> m_search_path;
    PluginLogSink m_log;
    std::map<std::string, std::shared_ptr<PluginLibrary>> m_loaded;
};

}  // namespace tamarin

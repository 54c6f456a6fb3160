#include "live/plugin_reloader.h"

#include "core/elf_file.h"
#include "reload/content_hash.h"

namespace tamarin {

namespace fs = std::filesystem;

PluginReloader::PluginReloader(PluginRegistry& registry, ShadowDir shadow, PluginLogSink log)
    : m_registry(registry), m_shadow(std::move(shadow)), m_log(std::move(log)) {}

PluginReloader::Result PluginReloader::reload(const std::string& name, bool force) {
    Result result;
    // find
    const auto file = m_registry.find(name);
    if (!file) return result;
    result.file = *file;
    // check
    const std::optional<std::uint64_t> hash = ContentHash::of_file(*file);
    if (!force && unchanged(name, *file, hash)) {
        result.outcome = Outcome::unchanged;
        return result;
    }
    result.outcome = Outcome::kept;
    // A linker may close the file before it is all there; its next write is another change.
    if (!is_complete_elf(*file)) {
        result.error = Diagnostic::warning(file->string(), 0, 0,
                                           "plugin '" + name + "' is not a complete library (still being written?)");
        return result;
    }
    // copy, open, describe
    auto library = open_copy(name, *file);
    if (!library) {
        result.error = library.error();
        return result;
    }
    // adopt
    m_registry.adopt(name, *library);
    m_adopted[name] = Adopted{*file, hash.value_or(0)};
    result.outcome = Outcome::adopted;
    return result;
}

bool PluginReloader::unchanged(const std::string& name, const fs::path& file,
                               const std::optional<std::uint64_t>& hash) const {
    const auto known = m_adopted.find(name);
    return known != m_adopted.end() && known->second.file == file && hash && known->second.hash == *hash;
}

Expected<std::shared_ptr<PluginLibrary>> PluginReloader::open_copy(const std::string& name, const fs::path& file) {
    // dlopen never maps the file a compiler writes: a private copy is loaded instead.
    auto copy = m_shadow.copy(file);
    if (!copy) return copy.error();
    auto library = PluginLibrary::open(*copy, name, m_log, file);
    std::error_code ec;
    fs::remove(*copy, ec);  // the mapping stays: nothing piles up in the shadow folder
    if (!library) return library.error();
    if (auto description = (*library)->describe(); !description) return description.error();
    return library;
}

std::optional<fs::path> PluginReloader::adopted_file(const std::string& name) const {
    const auto known = m_adopted.find(name);
    if (known == m_adopted.end()) return std::nullopt;
    return known->second.file;
}

}  // namespace tamarin

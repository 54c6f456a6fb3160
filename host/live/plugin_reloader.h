// A plugin rebuilt while the session runs, taken in by named steps (as cr.h names its load, step
// and rollback):
//   find      the library on the plugin path, through PluginRegistry (the one search);
//   check     unchanged bytes (content hash) need nothing; a file the linker is still writing
//             (not a complete ELF library) is refused until its next write;
//   copy      into the shadow folder, so dlopen never maps the file a compiler writes;
//   open      the copy (PluginLibrary: probe, dlopen, ABI checks; its messages name the file
//             the user built, PluginLibrary::origin, never the copy);
//   describe  once, validated, before anything depends on the new library;
//   adopt     the registry serves it from now on; or keep: whatever failed, the library
//             loaded before stays in use and the error says why.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "plugin/plugin_registry.h"
#include "reload/shadow_dir.h"

namespace tamarin {

class PluginReloader {
public:
    enum class Outcome {
        adopted,    // a new library serves the plugin
        unchanged,  // the bytes adopted already: nothing done
        not_found,  // no <name>.so on the path (the planner reports it, with the search path)
        kept,       // the file was refused: `error` says why; the old library (if any) stays
    };
    struct Result {
        Outcome outcome = Outcome::not_found;
        std::filesystem::path file;       // the library on the path (found)
        std::optional<Diagnostic> error;  // with kept
    };

    PluginReloader(PluginRegistry& registry, ShadowDir shadow, PluginLogSink log);

    // find, check, copy, open, describe, adopt or keep. `force` reloads unchanged bytes too
    // (key R: every plugin from a fresh copy).
    Result reload(const std::string& name, bool force);
    // The library adopted for `name` through here; nullopt when none was.
    std::optional<std::filesystem::path> adopted_file(const std::string& name) const;
    // Where `name` is on the path now (find alone).
    std::optional<std::filesystem::path> find(const std::string& name) const { return m_registry.find(name); }

private:
    struct Adopted {
        std::filesystem::path file;
        std::uint64_t hash = 0;
    };
    bool unchanged(const std::string& name, const std::filesystem::path& file,
                   const std::optional<std::uint64_t>& hash) const;
    // copy + open + describe: the new library, or why it is refused.
    Expected<std::shared_ptr<PluginLibrary>> open_copy(const std::string& name, const std::filesystem::path& file);

    PluginRegistry& m_registry;
    ShadowDir m_shadow;
    PluginLogSink m_log;
    std::map<std::string, Adopted> m_adopted;
};

}  // namespace tamarin

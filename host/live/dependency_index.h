// Which techniques read which files: the shader sources their programs were built from (through
// #include too) and the images their textures are read from, each file under its canonical path
// (symlinks and `..` resolved). Kept with the renderer, technique by technique, when a renderer is
// adopted or a technique rebuilt, so a change set looks its files up instead of walking every
// plan again.
#pragma once

#include <cstddef>
#include <filesystem>
#include <set>
#include <vector>

#include "render/technique_renderer.h"

namespace tamarin {

// Paths compared as the same file: symlinks and `..` resolved (the file itself may be gone).
std::filesystem::path file_key(const std::filesystem::path& file);

class DependencyIndex {
public:
    struct Texture {
        std::filesystem::path key;    // file_key(named)
        std::filesystem::path named;  // as the workspace names it: what the texture cache knows
    };

    // Forgets every technique, then indexes `techniques` (a renderer's, in its order).
    void index_all(const std::vector<const TechniqueRenderer*>& techniques);
    // Technique `i` was built anew: what it reads now replaces what it read before.
    void index(std::size_t i, const TechniqueRenderer& technique);

    std::size_t technique_count() const { return m_files.size(); }
    // Every file technique `i` reads (sources and textures), canonical.
    const std::vector<std::filesystem::path>& files_of(std::size_t i) const { return m_files[i]; }
    const std::vector<Texture>& textures_of(std::size_t i) const { return m_textures[i]; }
    // Whether any technique reads `key` (a canonical path).
    bool is_read(const std::filesystem::path& key) const { return m_known.count(key) > 0; }

private:
    void store(std::size_t i, const TechniqueRenderer& technique);
    void rebuild_known();

    std::vector<std::vector<std::filesystem::path>> m_files;
    std::vector<std::vector<Texture>> m_textures;
    std::set<std::filesystem::path> m_known;
};

}  // namespace tamarin

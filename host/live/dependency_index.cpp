#include "live/dependency_index.h"

namespace tamarin {

namespace fs = std::filesystem;

fs::path file_key(const fs::path& file) {
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(file, ec);
    return ec ? file.lexically_normal() : canonical;
}

namespace {

// Every file a technique's textures are read from, as the workspace names them.
std::vector<fs::path> texture_files(const TechniqueDesc& entry) {
    std::vector<fs::path> files;
    for (const auto& t : entry.textures) {
        const auto read = files_of(t.origin);
        files.insert(files.end(), read.begin(), read.end());
    }
    return files;
}

}  // namespace

void DependencyIndex::index_all(const std::vector<const TechniqueRenderer*>& techniques) {
    m_files.assign(techniques.size(), {});
    m_textures.assign(techniques.size(), {});
    for (std::size_t i = 0; i < techniques.size(); ++i) store(i, *techniques[i]);
    rebuild_known();
}

void DependencyIndex::index(std::size_t i, const TechniqueRenderer& technique) {
    store(i, technique);
    rebuild_known();
}

void DependencyIndex::store(std::size_t i, const TechniqueRenderer& technique) {
    if (i >= m_files.size()) {
        m_files.resize(i + 1);
        m_textures.resize(i + 1);
    }
    const TechniquePlan& plan = technique.plan();
    std::vector<fs::path> files;
    std::vector<Texture> textures;
    for (const auto& file : plan.dependencies()) files.push_back(file_key(file));
    for (const auto& named : texture_files(plan.entry)) {
        textures.push_back({file_key(named), named});
        files.push_back(textures.back().key);
    }
    m_files[i] = std::move(files);
    m_textures[i] = std::move(textures);
}

void DependencyIndex::rebuild_known() {
    m_known.clear();
    for (const auto& files : m_files) m_known.insert(files.begin(), files.end());
}

}  // namespace tamarin

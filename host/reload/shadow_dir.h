// A private folder for plugin shadow copies, removed with everything in it when it goes away.
// Libraries still loaded from it keep working: Linux keeps an unlinked file's mapping.
#pragma once

#include <filesystem>
#include <utility>

#include "core/expected.h"

namespace tamarin {

class ShadowDir {
public:
    // Creates "tamarin-shadow-XXXXXX" (mode 0700) in `parent`, or in the system temp folder when
    // `parent` is empty. dlopen needs a filesystem that allows executable mappings: pass a
    // parent in the build or cache folder where /tmp is mounted noexec.
    static Expected<ShadowDir> create(const std::filesystem::path& parent = {});

    ShadowDir(ShadowDir&& other) noexcept;
    ShadowDir& operator=(ShadowDir&& other) noexcept;
    ShadowDir(const ShadowDir&) = delete;
    ShadowDir& operator=(const ShadowDir&) = delete;
    ~ShadowDir();

    // Empty after a move.
    const std::filesystem::path& path() const { return m_path; }
    // make_shadow_copy(library, path()).
    Expected<std::filesystem::path> copy(const std::filesystem::path& library) const;

private:
    explicit ShadowDir(std::filesystem::path path) : m_path(std::move(path)) {}
    void remove();

    std::filesystem::path m_path;
};

}  // namespace tamarin

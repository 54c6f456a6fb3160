#include "reload/shadow_dir.h"

#include <stdlib.h>

#include <cerrno>
#include <string>
#include <system_error>
#include <utility>

#include "reload/plugin_shadow_copy.h"

namespace tamarin {

namespace fs = std::filesystem;

Expected<ShadowDir> ShadowDir::create(const fs::path& parent) {
    std::error_code ec;
    const fs::path base = parent.empty() ? fs::temp_directory_path(ec) : parent;
    if (ec) return Diagnostic::error("cannot find the temporary folder: " + ec.message());
    std::string pattern = (base / "tamarin-shadow-XXXXXX").string();
    // mkdtemp: a new name, created atomically, readable by us only.
    if (::mkdtemp(pattern.data()) == nullptr)
        return Diagnostic::error(base.string(), 0, 0,
                                 "cannot create shadow folder: " +
                                     std::generic_category().message(errno));
    return ShadowDir(fs::path(pattern));
}

ShadowDir::ShadowDir(ShadowDir&& other) noexcept : m_path(std::exchange(other.m_path, {})) {}

ShadowDir& ShadowDir::operator=(ShadowDir&& other) noexcept {
    if (this != &other) {
        remove();
        m_path = std::exchange(other.m_path, {});
    }
    return *this;
}

ShadowDir::~ShadowDir() { remove(); }

void ShadowDir::remove() {
    if (m_path.empty()) return;
    std::error_code ignored;
    fs::remove_all(m_path, ignored);
    m_path.clear();
}

Expected<fs::path> ShadowDir::copy(const fs::path& library) const {
    return make_shadow_copy(library, m_path);
}

}  // namespace tamarin

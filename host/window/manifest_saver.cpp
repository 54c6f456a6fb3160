#include "window/manifest_saver.h"

#include "core/atomic_file.h"
#include "core/file_access.h"
#include "manifest/load_workspace.h"

namespace tamarin {

namespace {
// A manifest is small: the reader's own cap (workspace.cpp) is far below this.
const FileLimits k_manifest_limits{16u << 20, {}};

bool same_failure(const Diagnostic& edited, const Expected<Workspace>& before) {
    return !before && before.error().message == edited.message;  // its line may move with a key added above it
}
}  // namespace

Status ManifestSaver::snapshot() {
    auto text = read_file_contents(m_manifest, k_manifest_limits);
    if (!text) return text.error();
    m_read = std::move(*text);
    return ok_status();
}

Expected<ManifestSaver::Outcome> ManifestSaver::save(const std::vector<UniformEdit>& edits, bool overwrite,
                                                     const std::vector<TableEdit>& table_edits) {
    auto now = read_file_contents(m_manifest, k_manifest_limits);
    if (!now) return now.error();
    if (*now != m_read && !overwrite) return Outcome::conflict;
    auto edited = apply_uniform_edits(*now, edits, m_manifest.string());
    if (!edited) return edited.error();
    if (!table_edits.empty()) {
        edited = apply_table_edits(*edited, table_edits, m_manifest.string());
        if (!edited) return edited.error();
    }
    // The same reader and limits as every load: a save that would not load is not written,
    // unless the file on disk fails the same way already (an edit made elsewhere that this
    // session overwrites into: the parse check above keeps everything but the saved keys).
    if (auto reads = load_workspace_text(*edited, m_manifest);
        !reads && !same_failure(reads.error(), load_workspace_text(*now, m_manifest))) {
        Diagnostic refused = reads.error();
        refused.message = "the save was not written: the edited manifest would not load: " + refused.message;
        return refused;
    }
    // In place: a symlinked manifest stays linked, its mode stays.
    if (auto written = rewrite_file_atomically(m_manifest, *edited); !written) return written.error();
    m_read = std::move(*edited);
    return Outcome::saved;
}

}  // namespace tamarin

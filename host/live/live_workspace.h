// The reload engine behind `tamarin watch` and `tamarin run`: a workspace that follows its files.
// It watches the workspace folder, the shader library and the plugin folders (inotify, no
// polling), and on every change set rebuilds exactly what depends on the changed files:
//   workspace.toml      → the whole workspace is planned and built again;
//   a shader file       → the techniques whose programs read it (through #include too);
//   a texture file      → the techniques that bind it, with the texture uploaded again;
//   a plugin <name>.so  → loaded from a shadow copy once complete (plugin_reloader.h), then
//                         its techniques.
// Whatever fails keeps the last good state drawing, and says why once; a deleted file keeps it
// until the file returns. The context is always a compatibility profile (it runs GLSL 4.50 core
// programs too), so no reload ever needs another context.
//
// The host makes one call per wake-up, update(draw), which runs the settle window itself (see
// update()).
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "live/dependency_index.h"
#include "live/plugin_reloader.h"
#include "live/session.h"
#include "live/technique_status.h"
#include "reload/file_watcher.h"

namespace tamarin {

struct LiveOptions {
    SessionOptions session;                     // window = true opens a window
    FileWatcherOptions watch;
    std::optional<ShaderLibrary> library;       // default: ShaderLibrary::default_library()
    std::vector<std::filesystem::path> ignore;  // folders whose changes mean nothing (the output)
    // The window's console: every diagnostic as it is printed.
    std::function<void(const Diagnostic&)> on_diagnostic;
    // Called once the context exists and before the first build, which takes seconds: the
    // window shows a status line instead of staying black.
    std::function<void(GlBackend&)> before_first_build;
};

// What one change set did.
struct LiveUpdate {
    bool handled = false;              // a change set was read (it may have changed nothing)
    bool reloaded = false;             // the workspace was rebuilt: every technique is new
                                       // (with failed: some did not build and are left out)
    std::vector<std::size_t> rebuilt;  // techniques built anew, ascending (when not reloaded)
    bool failed = false;               // an error was printed; the last good state stays
    bool changed() const { return reloaded || !rebuilt.empty(); }
};

class LiveWorkspace {
public:
    // Opens the context (a window when options.session.window), starts the watchers and builds
    // the workspace. A workspace that does not build yet is not fatal: the errors are printed
    // and ready() stays false until a change makes it build. Null, after printing why, when the
    // folder cannot be watched or no context can be made.
    static std::unique_ptr<LiveWorkspace> open(LiveOptions options);
    ~LiveWorkspace();
    LiveWorkspace(const LiveWorkspace&) = delete;
    LiveWorkspace& operator=(const LiveWorkspace&) = delete;

    bool ready() const { return m_renderer != nullptr; }
    WorkspaceRenderer& renderer() { return *m_renderer; }
    const WorkspaceRenderer& renderer() const { return *m_renderer; }
    GlBackend& backend() { return *m_backend; }
    PluginRegistry& plugins() { return *m_plugins; }
    const ShaderLibrary& library() const { return m_library; }
    const std::filesystem::path& root() const { return m_root; }
    std::vector<std::filesystem::path> watched_folders() const;

    // Readable when a change may be queued: wait on these (poll, or a thread for the window).
    std::vector<int> fds() const;
    // Set while a watched folder itself is gone: nothing wakes the fds when it returns, so call
    // update() at least this often.
    std::optional<std::chrono::milliseconds> wake_interval() const;

    // Reads what the watchers have queued (at once when nothing is) and applies it once the
    // burst has settled; `draw` (may be empty) is called with each update the caller could
    // show, and the one returned is the one to publish (write, present), which `draw` saw last.
    //
    // The settle window exists for bursts (a save-all, a checkout, an editor's several steps),
    // but the lone save is the common case, and waiting out its window before the rebuild would
    // add the whole window to every reload. So a change set of shader or texture files of a
    // built workspace is applied at once, and the settle window runs while `draw` renders the
    // result (tens of milliseconds on llvmpipe, more than the 5 ms window), its diagnostics
    // held. A quiet window then prints them; a burst that went on is applied again as a whole
    // (with every technique the first round tried), drawn again, and replaces it. The manifest,
    // plugins and models settle first. What the caller publishes reflects every event up to the
    // end of the quiet, as if it had waited first.
    LiveUpdate update(const std::function<void(const LiveUpdate&)>& draw = {});
    // Key R: every plugin from a fresh shadow copy, the workspace, every texture. On failure the
    // old state stays.
    LiveUpdate reload_all();

    // The error that keeps technique `i` (or the workspace) from its newest state; "" when none.
    std::string error_of(std::size_t i) const;
    // Technique builds attempted so far (the initial ones included): tests count rebuilds.
    std::size_t builds() const { return m_builds; }
    // Every technique of the workspace: those drawn (by renderer index), then those left out.
    const std::vector<TechniqueStatus>& techniques() const { return m_status; }
    // The workspace's techniques left out of the renderer because they did not build, while the
    // others draw; empty when every technique is drawn. Any change retries the whole workspace.
    std::vector<std::string> missing_techniques() const;
    // Those names joined by ", " for messages; "" when none.
    std::string missing_list() const;
    // Why the missing technique `name` did not build: its own first error (the plugin's, the
    // plan's or the build's), formatted `path:line:col: error: message`; "" when not missing.
    std::string missing_error(const std::string& name) const;

private:
    LiveWorkspace() = default;

    struct Reload {
        bool adopted = false;   // a new renderer replaced the old one (or the lack of one)
        bool complete = false;  // and it has every technique
    };
    // `also`: techniques rebuilt whatever the changes (those a superseded early update built).
    // Every technique it tried to build is left in m_attempted.
    LiveUpdate apply(const std::vector<std::filesystem::path>& changes, const std::set<std::size_t>& also = {});
    // The plugins among the changes, reloaded first; those adopted are returned.
    std::set<std::string> reload_plugins(const std::set<std::string>& names, LiveUpdate& update);
    // The shader and texture files among the changes: the techniques that read them rebuilt.
    void rebuild_readers(const std::set<std::filesystem::path>& files, const std::set<std::string>& adopted,
                         const std::set<std::size_t>& also, LiveUpdate& update);
    // What the watchers have queued now, without waiting; notes when events came.
    std::vector<std::filesystem::path> take_queued();
    // Reads until no event came for the settle window since the last one (never past the limit
    // counted from the burst's first event), and returns the changes seen.
    std::vector<std::filesystem::path> wait_quiet();
    // Whether a change set may be applied before its burst has settled: only shader and texture
    // files of a built workspace, whose rebuilds are redone from the files when the burst goes on.
    bool may_apply_early(const std::vector<std::filesystem::path>& changes) const;
    Reload reload_workspace(bool fresh_plugins);
    // Whether a renderer missing some techniques may replace the current one.
    bool may_adopt_partial(const WorkspaceRenderer& partial) const;
    bool rebuild(std::size_t i);
    bool is_plugin_folder(const std::filesystem::path& folder) const;
    TechniqueStatus* status_of(std::size_t i);

    // Every message goes through here: errors are remembered for the window, held while an
    // early update is drawn, or kept aside (m_capture) while a rebuild may not need a lost file.
    void report(const Diagnostic& d);
    void report_all(const Diagnostics& diagnostics);
    void note(const std::filesystem::path& file, const std::string& message);
    void print(const Diagnostic& d, bool is_note);
    void release_held();

    LiveOptions m_options;
    std::filesystem::path m_root;      // the workspace folder, canonical
    std::filesystem::path m_manifest;  // m_root / workspace.toml (or the .toml file given)
    ShaderLibrary m_library;
    std::unique_ptr<PluginRegistry> m_plugins;
    std::optional<PluginReloader> m_reloader;
    std::vector<std::filesystem::path> m_plugin_folders;  // canonical
    std::vector<std::filesystem::path> m_ignore;          // canonical
    std::vector<FileWatcher> m_watchers;
    std::unique_ptr<GlBackend> m_backend;
    std::unique_ptr<WorkspaceRenderer> m_renderer;  // null until the workspace first builds
    DependencyIndex m_dependencies;                 // of m_renderer's techniques

    // Failure state: one status per technique, and why the newest workspace.toml did not build
    // completely ("" when it did).
    std::vector<TechniqueStatus> m_status;
    std::string m_workspace_error;

    // Reporting: the first error since the last build began, diagnostics held while an early
    // update is drawn (with whether each is a note), and those kept aside by a rebuild.
    std::string m_first_error;
    bool m_holding = false;
    std::vector<std::pair<Diagnostic, bool>> m_held;
    std::vector<Diagnostic>* m_capture = nullptr;

    // The settle window: when the burst began, its last event, and reads that found events.
    std::set<std::size_t> m_attempted;
    std::chrono::steady_clock::time_point m_burst_start, m_last_event;
    std::uint64_t m_event_reads = 0;
    std::size_t m_builds = 0;
};

}  // namespace tamarin

#include "app/live_workspace.h"

#include "core/file_access.h"  // is_within
#include "core/watchdog.h"

#include <poll.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <utility>

#include "reload/content_hash.h"
#include "reload/plugin_shadow_copy.h"
#include "manifest/load_workspace.h"

namespace tamarin {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

// Paths compared as the same file: symlinks and `..` resolved (the file itself may be gone).
fs::path key(const fs::path& file) {
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(file, ec);
    return ec ? file.lexically_normal() : canonical;
}


bool file_exists(const fs::path& file) {
    std::error_code ec;
    return fs::exists(file, ec);
}

void replace_all(std::string& text, const std::string& from, const std::string& to) {
    if (from.empty()) return;
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
}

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

std::unique_ptr<LiveWorkspace> LiveWorkspace::open(LiveOptions options) {
    std::unique_ptr<LiveWorkspace> live(new LiveWorkspace());
    live->m_options = std::move(options);
    const SessionOptions& session = live->m_options.session;

    // The folder is watched; the manifest is workspace.toml in it, or the .toml file given.
    std::error_code ec;
    const ManifestLocation location = resolve_manifest(session.workspace);
    live->m_root = fs::canonical(location.folder, ec);
    if (ec || !fs::is_directory(live->m_root, ec)) {
        print_diagnostic(Diagnostic::error(session.workspace.string(), 0, 0,
                                           "cannot watch the workspace: it is not a folder"));
        return nullptr;
    }
    live->m_manifest = live->m_root / location.manifest.filename();
    live->m_library = live->m_options.library ? *live->m_options.library : ShaderLibrary::default_library();

    std::vector<fs::path> search_path = session.plugin_dirs;
    for (auto& dir : PluginRegistry::default_search_path()) search_path.push_back(dir);
    LiveWorkspace* self = live.get();
    live->m_plugins = std::make_unique<PluginRegistry>(search_path, [self](const Diagnostic& d) {
        self->report(d);
    });
    auto shadow = ShadowDir::create();
    if (!shadow) {
        print_diagnostic(shadow.error());
        return nullptr;
    }
    live->m_shadow = std::move(*shadow);
    for (const auto& dir : live->m_options.ignore) live->m_ignore.push_back(key(fs::absolute(dir, ec)));

    // Watch first, build second: a save made while the first build runs is not missed.
    std::vector<fs::path> roots{live->m_root};
    const auto add_root = [&](const fs::path& dir, std::vector<fs::path>* also) {
        std::error_code dir_ec;
        const fs::path canonical = fs::canonical(dir, dir_ec);
        if (dir_ec || !fs::is_directory(canonical, dir_ec)) return;  // a folder made later is not watched
        if (also) also->push_back(canonical);
        for (const auto& root : roots)
            if (is_within(canonical, root) || is_within(root, canonical)) return;
        roots.push_back(canonical);
    };
    for (const auto& dir : live->m_library.dirs) add_root(dir, nullptr);
    for (const auto& dir : search_path) add_root(dir, &live->m_plugin_folders);
    // A plugin's own shaders (PluginLibrary::shader_dirs): its folder is watched above, and
    // shaders/ beside it too, even when that is a link to the plugin's source folder (the
    // watcher does not follow links below a root, so the link's target becomes a root).
    for (const auto& dir : search_path) add_root(dir / "shaders", nullptr);
    // The asset folders ([workspace] assets) the manifest names now: their textures and models
    // re-upload on save like the workspace's own (one added later is watched after a restart).
    if (auto declared = load_workspace(live->m_manifest))
        for (const auto& dir : declared->asset_roots) add_root(dir, nullptr);
    for (const auto& root : roots) {
        auto watcher = FileWatcher::create(root, live->m_options.watch);
        if (!watcher) {
            print_diagnostic(watcher.error());
            if (root == live->m_root) return nullptr;
            continue;  // the workspace still reloads; this folder's changes are not seen
        }
        live->m_watchers.push_back(std::move(*watcher));
    }

    // The window opens before the workspace builds: it shows the build's status, and its
    // errors when the first build fails.
    GlContextRequest request;
    request.profile = GlProfile::compatibility;
    // A window opens at --size, else at a size that suits the monitor (its viewport renders at
    // whatever size the window then has, beside the panel).
    auto backend = session.window ? create_window_backend(request, session.width, session.height,
                                                          "Tamarin — " + live->m_root.filename().string())
                                  : create_headless_backend(request);
    if (!backend) {
        print_diagnostic(backend.error());
        return nullptr;
    }
    live->m_backend = std::move(*backend);
    live->m_backend->make_current();
    if (live->m_options.before_first_build) live->m_options.before_first_build(*live->m_backend);
    live->reload_workspace(false);
    // A technique the watchdog left out of this first build is tried again when it is changed.
    watchdog::end_quarantine();
    return live;
}

LiveWorkspace::~LiveWorkspace() {
    // GL objects go while their context is current; the libraries they came from go after.
    if (m_backend) m_backend->make_current();
    m_renderer.reset();
}

std::vector<fs::path> LiveWorkspace::watched_folders() const {
    std::vector<fs::path> folders;
    for (const auto& w : m_watchers) folders.push_back(w.root());
    return folders;
}

std::vector<int> LiveWorkspace::fds() const {
    std::vector<int> fds;
    for (const auto& w : m_watchers) fds.push_back(w.fd());
    return fds;
}

std::optional<std::chrono::milliseconds> LiveWorkspace::wake_interval() const {
    for (const auto& w : m_watchers)
        if (w.root_lost()) return std::chrono::milliseconds(250);
    return std::nullopt;
}

LiveUpdate LiveWorkspace::process() {
    LiveUpdate update = process_early();
    if (auto later = settle()) return *later;
    return update;
}

// The settle window exists for bursts (a save-all, a checkout, an editor's several steps), but
// the lone save is the common case, and waiting out its window before the rebuild would add the
// whole window to every reload. So the rebuild starts at the first event and the window runs
// beside it and the caller's draw (tens of milliseconds on llvmpipe, more than the 5 ms window):
// what the caller publishes still reflects every event up to the end of the quiet, as if it
// had waited first.
LiveUpdate LiveWorkspace::process_early() {
    if (auto later = settle()) return *later;  // the last provisional update was never settled
    std::vector<fs::path> changes = take_queued();
    if (changes.empty()) return {};
    m_burst_start = m_last_event = Clock::now();
    if (!may_apply_early(changes)) {
        for (auto& file : wait_quiet()) changes.push_back(std::move(file));
        return apply(changes);
    }
    m_held.clear();
    m_holding = true;
    LiveUpdate update = apply(changes);
    m_holding = false;
    if (!update.handled) {
        for (const auto& [d, is_note] : m_held) print(d, is_note);
        m_held.clear();
        return update;
    }
    m_provisional = true;
    m_early_changes = std::move(changes);
    m_early_update = update;
    m_early_attempted = m_attempted;
    m_early_event_reads = m_event_reads;
    return update;
}

std::optional<LiveUpdate> LiveWorkspace::settle() {
    if (!m_provisional) return std::nullopt;
    m_provisional = false;
    const std::vector<fs::path> more = wait_quiet();
    // Any event counts, not only changed bytes: a file the early build read half-written and
    // that then got its old bytes back is no change to the watcher, but the build saw neither.
    if (more.empty() && m_event_reads == m_early_event_reads) {
        for (const auto& [d, is_note] : m_held) print(d, is_note);
        m_held.clear();
        return std::nullopt;
    }
    // The burst went on: its provisional build (and what it said) is superseded. Applying the
    // whole burst again, with every technique the first round tried, leaves the state that one
    // round after the quiet would have left (a technique the first round built and the burst
    // then broke keeps that build: it was the newest good one).
    m_held.clear();
    std::vector<fs::path> all = std::move(m_early_changes);
    all.insert(all.end(), more.begin(), more.end());
    LiveUpdate update = apply(all, m_early_attempted);
    update.handled = true;
    if (!update.reloaded) {
        std::set<std::size_t> rebuilt(update.rebuilt.begin(), update.rebuilt.end());
        rebuilt.insert(m_early_update.rebuilt.begin(), m_early_update.rebuilt.end());
        update.rebuilt.assign(rebuilt.begin(), rebuilt.end());
    }
    return update;
}

std::vector<fs::path> LiveWorkspace::take_queued() {
    bool events = false;
    for (auto& watcher : m_watchers) events = watcher.read_queued() || events;
    if (events) {
        m_last_event = Clock::now();
        ++m_event_reads;
    }
    std::vector<fs::path> changes;
    for (auto& watcher : m_watchers) {
        std::vector<fs::path> found = watcher.take_changes();
        changes.insert(changes.end(), found.begin(), found.end());
        report_all(watcher.take_problems());
    }
    return changes;
}

std::vector<fs::path> LiveWorkspace::wait_quiet() {
    const auto settle = std::max(m_options.watch.settle, std::chrono::milliseconds(0));
    const auto limit = std::max(m_options.watch.settle_limit, settle);
    std::vector<pollfd> fds;
    for (const auto& watcher : m_watchers) fds.push_back({watcher.fd(), POLLIN, 0});
    std::vector<fs::path> found;
    for (;;) {
        const auto now = Clock::now();
        const auto end = std::min(m_last_event + settle, m_burst_start + limit);
        if (now >= end) break;
        const auto left = std::chrono::duration_cast<std::chrono::nanoseconds>(end - now);
        timespec wait_for{};
        wait_for.tv_sec = static_cast<time_t>(left.count() / 1000000000);
        wait_for.tv_nsec = static_cast<long>(left.count() % 1000000000);
        const int ready = ::ppoll(fds.data(), fds.size(), &wait_for, nullptr);
        if (ready < 0 && errno == EINTR) continue;
        if (ready <= 0) break;
        for (auto& file : take_queued()) found.push_back(std::move(file));
    }
    return found;
}

bool LiveWorkspace::may_apply_early(const std::vector<fs::path>& changes) const {
    if (!m_renderer || m_workspace_failed) return false;
    const fs::path manifest = key(m_manifest);
    const MeshDesc& mesh = m_renderer->workspace().scene.mesh;
    const std::optional<fs::path> model =
        mesh.file ? std::optional<fs::path>(key(*mesh.file))
                  : mesh.vertices_file ? std::optional<fs::path>(key(*mesh.vertices_file)) : std::nullopt;
    for (const auto& change : changes) {
        const fs::path file = key(change);
        if (file == manifest || (model && file == *model)) return false;
        if (file.extension() == ".so" && is_plugin_folder(file.parent_path())) return false;
    }
    return true;
}

LiveUpdate LiveWorkspace::reload_all() {
    (void)settle();  // a key press between a provisional update and its settling
    LiveUpdate update;
    update.handled = true;
    const Reload reload = reload_workspace(true);
    update.reloaded = reload.adopted;
    update.failed = !reload.complete;
    return update;
}

std::string LiveWorkspace::error_of(std::size_t i) const {
    if (!m_workspace_error.empty()) return m_workspace_error;
    const auto found = m_technique_errors.find(i);
    return found == m_technique_errors.end() ? std::string() : found->second;
}

LiveUpdate LiveWorkspace::apply(const std::vector<fs::path>& changes, const std::set<std::size_t>& also) {
    m_attempted.clear();
    LiveUpdate update;
    const fs::path manifest = key(m_manifest);
    bool manifest_changed = false;
    std::set<std::string> plugin_changes;
    std::set<fs::path> files;
    for (const auto& change : changes) {
        const fs::path file = key(change);
        if (std::any_of(m_ignore.begin(), m_ignore.end(), [&](const fs::path& f) { return is_within(file, f); }))
            continue;
        if (file == manifest) manifest_changed = true;
        else if (file.extension() == ".so" && is_plugin_folder(file.parent_path()))
            plugin_changes.insert(file.stem().string());
        else
            files.insert(file);
    }
    if (!manifest_changed && plugin_changes.empty() && files.empty()) return update;
    update.handled = true;

    // Plugins first, so that the techniques planned below see the new library.
    std::set<std::string> adopted;
    for (const auto& name : plugin_changes) {
        const auto loaded = m_plugin_sources.find(name);
        if (loaded == m_plugin_sources.end()) continue;  // nobody uses it yet: a workspace that needs it loads it
        const auto current = find_plugin_file(name);
        if (!current) {
            note(loaded->second.file, "plugin '" + name + "' is gone; keeping the loaded one until it returns");
            continue;
        }
        auto result = load_plugin(name, false);
        if (!result) {
            Diagnostic d = result.error();
            d.message += "; keeping the loaded version";
            report(std::move(d));
            update.failed = true;
        } else if (*result) {
            adopted.insert(name);
            note(*current, "reloaded plugin '" + name + "'");
        }
    }

    // A changed model (or vertices file) is re-read with the workspace (the mesh is shared by
    // every technique).
    const MeshDesc* scene_mesh = m_renderer ? &m_renderer->workspace().scene.mesh : nullptr;
    if (scene_mesh && (scene_mesh->file || scene_mesh->vertices_file)) {
        const fs::path model = key(scene_mesh->file ? *scene_mesh->file : *scene_mesh->vertices_file);
        if (files.erase(model)) {
            if (file_exists(model)) manifest_changed = true;
            else note(model, "deleted; keeping the last good model until it returns");
            if (!manifest_changed && plugin_changes.empty() && files.empty()) return update;
        }
    }
    if (manifest_changed && !file_exists(m_manifest)) {
        note(m_manifest, "deleted; keeping the last good workspace until it returns");
        manifest_changed = false;
    }
    // A workspace that did not build is retried on every change: any file may be the fix (a
    // plugin that appeared, an include that was missing).
    if (manifest_changed || m_workspace_failed || !m_renderer) {
        if (manifest_changed || !files.empty() || !plugin_changes.empty()) {
            const Reload reload = reload_workspace(false);
            update.reloaded = reload.adopted;
            update.failed = !reload.complete;
        }
        return update;
    }

    WorkspaceRenderer& renderer = *m_renderer;
    const std::size_t count = renderer.technique_count();
    std::vector<std::vector<fs::path>> dependencies(count);
    std::set<fs::path> known;
    for (std::size_t i = 0; i < count; ++i) {
        dependencies[i] = technique_files(i);
        known.insert(dependencies[i].begin(), dependencies[i].end());
        // Forget the uploads of changed images so that the rebuilds below read them again; a
        // technique that is not rebuilt keeps drawing with the texture it holds.
        for (const auto& texture : texture_files(renderer.technique(i).plan().entry))
            if (files.count(key(texture))) renderer.invalidate_texture_file(texture);
    }
    // A new file nobody reads yet may be what a failed technique was missing.
    const bool new_file = std::any_of(files.begin(), files.end(),
                                      [&](const fs::path& f) { return !known.count(f) && file_exists(f); });

    std::set<fs::path> noted;
    for (std::size_t i = 0; i < count; ++i) {
        std::vector<fs::path> gone;
        bool touched = false;
        for (const auto& file : dependencies[i]) {
            if (!files.count(file)) continue;
            touched = true;
            if (!file_exists(file)) gone.push_back(file);
        }
        const bool plugin = adopted.count(renderer.technique(i).plan().entry.plugin) > 0;
        const bool retry = m_technique_errors.count(i) > 0 && new_file;
        if (!touched && !plugin && !retry && !also.count(i)) continue;
        m_attempted.insert(i);
        if (gone.empty()) {
            if (rebuild(i)) update.rebuilt.push_back(i);
            else update.failed = true;
            continue;
        }
        // A file it read is gone. It may no longer need it (the same save dropped the
        // #include); otherwise it waits, with a note rather than the error, for the file.
        std::vector<Diagnostic> quiet;
        m_capture = &quiet;
        const bool built = rebuild(i);
        m_capture = nullptr;
        if (built) {
            update.rebuilt.push_back(i);
            continue;
        }
        for (const auto& file : gone)
            if (noted.insert(file).second)
                note(file, "deleted; keeping the last good state until it returns");
        m_technique_errors[i] = "waiting for " + display_path(gone.front()) + " to return";
    }
    return update;
}

LiveWorkspace::Reload LiveWorkspace::reload_workspace(bool fresh_plugins) {
    m_first_error.clear();
    const std::string& only = m_options.session.technique;
    Reload result;
    [&] {
        auto workspace = load_workspace(m_manifest);
        if (!workspace) {
            report(workspace.error());
            return;
        }
        // A technique whose plugin or plan fails is left out like one that fails to build.
        std::vector<std::string> failed;
        std::map<std::string, std::string> failed_errors;  // each one's own, for the window
        const auto fail = [&](const std::string& name, const Diagnostic& error) {
            failed.push_back(name);
            failed_errors.try_emplace(name, format_diagnostic(with_library_paths(error)));
        };
        std::erase_if(workspace->techniques, [&](const TechniqueDesc& entry) {
            if (!only.empty() && entry.name != only) return false;
            if (entry.plugin.empty()) return false;  // passes as data: no library to load
            auto loaded = load_plugin(entry.plugin, fresh_plugins);
            if (loaded) return false;
            report(loaded.error());
            fail(entry.name, loaded.error());
            return true;
        });
        if (workspace->techniques.empty()) return;
        const ReplayDesc replay = workspace->replay;
        std::vector<TechniqueFailure> unplanned;
        auto plan = plan_workspace(std::move(*workspace), *m_plugins, m_library, only, &unplanned);
        for (const auto& f : unplanned) {
            report(f.error);
            fail(f.name, f.error);
        }
        if (!plan) {
            if (unplanned.empty()) report(plan.error());  // else it is the first of those
            return;
        }
        m_builds += plan->techniques.size();
        const SessionOptions& session = m_options.session;
        Diagnostics diagnostics;
        m_backend->make_current();
        std::vector<TechniqueFailure> unbuilt;
        auto renderer = WorkspaceRenderer::create(
            std::move(*plan), session.width > 0 ? session.width : replay.width,
            session.height > 0 ? session.height : replay.height, frame_precision(replay), diagnostics, &unbuilt);
        for (const auto& f : unbuilt) fail(f.name, f.error);
        report_all(diagnostics);
        if (!renderer || (!failed.empty() && !may_adopt_partial(*renderer))) return;
        m_renderer = std::move(renderer);
        m_missing = std::move(failed);
        m_missing_errors = std::move(failed_errors);
        m_technique_errors.clear();  // indices of the old renderer
        result.adopted = true;
        result.complete = m_missing.empty();
    }();
    m_workspace_failed = !result.complete;
    if (result.complete) m_workspace_error.clear();
    else m_workspace_error = m_first_error.empty() ? "the workspace did not build" : m_first_error;
    return result;
}

std::string LiveWorkspace::missing_list() const {
    std::string list;
    for (const auto& name : m_missing) list += (list.empty() ? "" : ", ") + name;
    return list;
}

// One broken technique need not blank the others: a renderer without it is shown when there is
// nothing to show yet, or in place of one that lacks more. It never replaces a complete one,
// which holds the last good build of every technique.
bool LiveWorkspace::may_adopt_partial(const WorkspaceRenderer& partial) const {
    if (!m_renderer) return true;
    if (m_missing.empty()) return false;
    for (std::size_t i = 0; i < m_renderer->technique_count(); ++i) {
        bool kept = false;
        for (std::size_t j = 0; j < partial.technique_count(); ++j)
            kept = kept || partial.technique(j).name() == m_renderer->technique(i).name();
        if (!kept) return false;
    }
    return true;
}

bool LiveWorkspace::rebuild(std::size_t i) {
    ++m_builds;
    m_first_error.clear();
    // A copy: the technique being replaced owns the entry.
    const TechniqueDesc entry = m_renderer->technique(i).plan().entry;
    bool built = false;
    auto plan = plan_technique(entry, m_renderer->workspace(), *m_plugins, m_library);
    if (!plan) {
        report(plan.error());
    } else {
        Diagnostics diagnostics;
        m_backend->make_current();
        built = m_renderer->replace_technique(i, std::move(*plan), diagnostics);
        report_all(diagnostics);
    }
    if (built) m_technique_errors.erase(i);
    else m_technique_errors[i] = m_first_error.empty() ? "the technique did not build" : m_first_error;
    return built;
}

Expected<bool> LiveWorkspace::load_plugin(const std::string& name, bool force) {
    const auto file = find_plugin_file(name);
    if (!file) return false;  // the planner reports it, with the search path
    const std::optional<std::uint64_t> hash = ContentHash::of_file(*file);
    const auto known = m_plugin_sources.find(name);
    if (!force && known != m_plugin_sources.end() && known->second.file == *file && hash &&
        known->second.hash == *hash)
        return false;
    // A linker may close the file before it is all there; its next write is another change.
    if (!is_complete_elf(*file))
        return Diagnostic::warning(file->string(), 0, 0,
                                   "plugin '" + name + "' is not a complete library (still being written?)");
    // dlopen never maps the file a compiler writes: a private copy is loaded instead.
    auto copy = m_shadow->copy(*file);
    if (!copy) return copy.error();
    m_shadow_names[*copy] = *file;
    auto library = PluginLibrary::open(*copy, name, [this](const Diagnostic& d) { report(d); }, *file);
    std::error_code ec;
    fs::remove(*copy, ec);  // the mapping stays: nothing piles up in the shadow folder
    if (!library) return library.error();
    if (auto description = (*library)->describe(); !description) return description.error();
    m_plugins->adopt(name, *library);
    m_plugin_sources[name] = PluginSource{*file, hash.value_or(0)};
    return true;
}

std::optional<fs::path> LiveWorkspace::find_plugin_file(const std::string& name) const {
    for (const auto& dir : m_plugins->search_path()) {
        const fs::path file = dir / (name + ".so");
        std::error_code ec;
        if (fs::is_regular_file(file, ec)) return file;
    }
    return std::nullopt;
}

std::vector<fs::path> LiveWorkspace::technique_files(std::size_t i) const {
    const TechniquePlan& plan = m_renderer->technique(i).plan();
    std::vector<fs::path> files;
    for (const auto& file : plan.dependencies()) files.push_back(key(file));
    for (const auto& file : texture_files(plan.entry)) files.push_back(key(file));
    return files;
}

bool LiveWorkspace::is_plugin_folder(const fs::path& folder) const {
    return std::find(m_plugin_folders.begin(), m_plugin_folders.end(), folder) != m_plugin_folders.end();
}

std::string LiveWorkspace::missing_error(const std::string& name) const {
    const auto found = m_missing_errors.find(name);
    return found == m_missing_errors.end() ? std::string() : found->second;
}

Diagnostic LiveWorkspace::with_library_paths(Diagnostic d) const {
    for (const auto& [copy, library] : m_shadow_names) {
        replace_all(d.file, copy.string(), library.string());
        replace_all(d.message, copy.string(), library.string());
    }
    return d;
}

void LiveWorkspace::report(Diagnostic d) {
    d = with_library_paths(std::move(d));
    if (d.severity == Severity::error && m_first_error.empty()) m_first_error = format_diagnostic(d);
    if (m_capture) m_capture->push_back(std::move(d));
    else if (m_holding) m_held.emplace_back(std::move(d), false);
    else print(d, false);
}

void LiveWorkspace::print(const Diagnostic& d, bool is_note) {
    if (is_note) {
        std::fprintf(stderr, "%s\n", format_diagnostic(d).c_str());
        return;
    }
    if (m_options.on_diagnostic) m_options.on_diagnostic(d);
    print_diagnostic(d);
}

void LiveWorkspace::report_all(const Diagnostics& diagnostics) {
    for (const auto& d : diagnostics) report(d);
}

void LiveWorkspace::note(const fs::path& file, const std::string& message) {
    // Printed whatever --verbose says: these are what the user's last save did.
    Diagnostic d{Severity::note, display_path(file), 0, 0, message};
    if (m_holding) m_held.emplace_back(std::move(d), true);
    else print(d, true);
}

}  // namespace tamarin

// tamarin run: the workspace in a window, following its files, with the artist's panel beside
// the viewport (window/: Dear ImGui). It draws only when something changed (a key, the mouse,
// a damaged window, a rebuilt technique) unless the technique reads time, and then at most at
// the display's rate (or --fps); otherwise it blocks in the window's event wait, which a
// watcher thread interrupts when an inotify descriptor becomes readable. All GL and all
// reloading happen on the main thread; the GL itself is in window/ and render/.
#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <optional>
#include <thread>
#include <utility>

#include "app/commands.h"
#include "app/live_workspace.h"
#include "app/orbit_camera.h"
#include "app/stop_signal.h"
#include "core/atomic_file.h"
#include "core/watchdog.h"
#include "window/artist_panel.h"
#include "window/dear_imgui.h"
#include "window/editor_command.h"
#include "window/light_fields.h"
#include "window/manifest_saver.h"
#include "window/material_fields.h"
#include "window/playback_clock.h"
#include "app/window_recording.h"
#include "window/tweak_set.h"
#include "window/viewport.h"

namespace tamarin {

namespace fs = std::filesystem;

namespace {

// Blocks on the watcher descriptors on its own thread and wakes the window's event wait when one
// is readable. Then it waits for the main thread to say it has read them, so a descriptor that
// stays readable until then does not make it spin.
class WatchWaker {
public:
    WatchWaker(std::vector<int> fds, GlBackend& window)
        : m_fds(std::move(fds)), m_window(window), m_done(::eventfd(0, EFD_CLOEXEC)),
          m_quit(::eventfd(0, EFD_CLOEXEC)) {
        if (m_done >= 0 && m_quit >= 0) m_thread = std::thread([this] { run(); });
    }
    ~WatchWaker() {
        signal(m_quit);
        if (m_thread.joinable()) m_thread.join();
        for (int fd : {m_done, m_quit})
            if (fd >= 0) ::close(fd);
    }
    WatchWaker(const WatchWaker&) = delete;
    WatchWaker& operator=(const WatchWaker&) = delete;

    // Main thread: true when a descriptor was readable; then call done() once it is handled.
    bool take() { return m_pending.exchange(false); }
    void done() { signal(m_done); }
    // How long the thread may block before waking anyway (a lost watched folder); -1 = forever.
    void set_interval(int milliseconds) { m_interval = milliseconds; }

private:
    static void signal(int fd) {
        const std::uint64_t one = 1;
        if (fd >= 0) [[maybe_unused]] const ssize_t ignored = ::write(fd, &one, sizeof one);
    }
    // Blocks until `fd` is readable (and reads it) or m_quit is; false for quit.
    bool wait_for(int fd) {
        pollfd fds[2] = {{fd, POLLIN, 0}, {m_quit, POLLIN, 0}};
        while (::poll(fds, 2, -1) < 0 && errno == EINTR) {}
        if (fds[1].revents != 0) return false;
        std::uint64_t count = 0;
        [[maybe_unused]] const ssize_t ignored = ::read(fd, &count, sizeof count);
        return true;
    }
    void run() {
        std::vector<pollfd> fds;
        for (int fd : m_fds) fds.push_back({fd, POLLIN, 0});
        fds.push_back({m_quit, POLLIN, 0});
        for (;;) {
            const int ready = ::poll(fds.data(), fds.size(), m_interval.load());
            if (ready < 0 && errno == EINTR) continue;
            if (fds.back().revents != 0) return;
            m_pending = true;
            m_window.post_empty_event();
            if (!wait_for(m_done)) return;
        }
    }

    std::vector<int> m_fds;
    GlBackend& m_window;
    int m_done, m_quit;
    std::atomic<bool> m_pending{false};
    std::atomic<int> m_interval{-1};
    std::thread m_thread;
};

bool same_camera(const CameraDesc& a, const CameraDesc& b) {
    return a.eye == b.eye && a.target == b.target && a.up == b.up && a.fov_y_degrees == b.fov_y_degrees &&
           a.near_plane == b.near_plane && a.far_plane == b.far_plane;
}

bool save(const Image& image, const fs::path& file) {
    if (auto saved = save_image(image, file); !saved) {
        print_diagnostic(saved.error());
        return false;
    }
    std::printf("%s\n", file.string().c_str());
    return true;
}

// Frames per second when neither --fps nor the display says (Xvfb reports no rate).
constexpr double k_fallback_refresh_rate = 60.0;
// Frames drawn after the last input: ImGui settles hover and release states over a few.
constexpr int k_frames_after_input = 3;
// The console keeps the diagnostics of the newest change set, at most this many.
constexpr std::size_t k_console_lines = 200;

// First line of an error, for the title bar.
std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

// The newest write among a technique's files and the manifest: when the save happened.
std::optional<fs::file_time_type> newest_write(const TechniqueRenderer& technique, const fs::path& manifest) {
    std::optional<fs::file_time_type> newest;
    std::vector<fs::path> files = technique.plan().dependencies();
    files.push_back(manifest);
    for (const auto& file : files) {
        std::error_code ec;
        const auto t = fs::last_write_time(file, ec);
        if (!ec && (!newest || t > *newest)) newest = t;
    }
    return newest;
}

// The UI dies before the window it draws in: members go in reverse order.
struct WindowSession {
    std::unique_ptr<LiveWorkspace> live;
    std::unique_ptr<DearImGui> ui;
    ~WindowSession() {
        if (live && ui) live->backend().make_current();
        ui.reset();
    }
};

}  // namespace

int run_command(const RunOptions& options) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    const int stop_fd = install_stop_signals();
    const fs::path screenshots =
        options.screenshot_dir.empty() ? default_output(options.session.workspace) : options.screenshot_dir;
    // Tests and automation: where the panel put its controls, rewritten after each frame.
    const char* layout_env = std::getenv("TAMARIN_PANEL_LAYOUT");
    const fs::path layout_file = layout_env && *layout_env ? fs::path(layout_env) : fs::path();

    WindowSession session;
    std::vector<Diagnostic> console;
    bool console_fresh = false;  // the next diagnostic starts a new change set's list
    LiveOptions live_options;
    live_options.session = options.session;
    live_options.session.window = true;
    live_options.ignore.push_back(screenshots);
    live_options.on_diagnostic = [&](const Diagnostic& d) {
        if (console_fresh) console.clear(), console_fresh = false;
        if (console.size() < k_console_lines) console.push_back(d);
    };
    auto build_start = std::chrono::steady_clock::now();
    live_options.before_first_build = [&](GlBackend& backend) {
        auto ui = DearImGui::attach(backend);
        if (!ui) {
            print_diagnostic(ui.error());
            return;
        }
        session.ui = std::move(*ui);
        int w = 0, h = 0;
        backend.framebuffer_size(w, h);
        // Two frames: ImGui sizes an auto-resized window on its first frame and shows it on the next.
        std::string status_line;
        for (int frame = 0; frame < 2; ++frame) {
            session.ui->begin_frame();
            status_line = ArtistPanel::draw_status("building " + options.session.workspace.filename().string() + " ...");
            clear_window(w, h);
            session.ui->render();
            backend.present();
        }
        if (!layout_file.empty()) [[maybe_unused]] auto written = write_file_atomically(layout_file, status_line + "\n");
        build_start = std::chrono::steady_clock::now();  // the build alone, not the window's opening
    };
    session.live = LiveWorkspace::open(std::move(live_options));
    auto& live = session.live;
    if (!live) return k_exit_error;
    if (!session.ui) return k_exit_error;
    if (options.screenshot_and_exit && (!live->ready() || !live->missing_techniques().empty())) return k_exit_error;
    GlBackend& window = live->backend();
    DearImGui& ui = *session.ui;
    ArtistPanel panel;
    Viewport viewport;
    TweakSet tweaks;
    LightTweaks light_tweaks;  // the scene's: shared by every technique
    ManifestSaver saver(live->root() / "workspace.toml");
    if (live->ready()) saver.adopt(live->renderer().workspace().manifest_text);
    else if (auto read = saver.snapshot(); !read) print_diagnostic(read.error());
    FrameStats stats;
    stats.gpu_timer_meaningful = viewport.gpu_timer_meaningful();
    stats.build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - build_start).count();
    bool save_conflict = false;
    std::string save_status;
    std::optional<fs::file_time_type> awaited_write;  // a rebuild waiting to be shown

    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    const auto wall = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
    PlaybackClock playback;
    // Key V / the record button: the viewport at a fixed rate from the playback clock.
    RecordingOptions recording_options = options.recording;
    if (recording_options.file.empty()) recording_options.file = screenshots / "recording.mp4";
    WindowRecording recording(std::move(recording_options));
    bool toggle_recording = false;

    std::size_t current = 0;
    bool dirty = true, screenshot = false, reload = false, quit = false;
    // Bumped by everything that changes what the viewport shows (camera, values, rebuilds,
    // picks, time jumps): a frame drawn for the panel alone (the pointer moving over it)
    // shows the image already in the viewport instead of rendering the technique again.
    std::uint64_t scene_generation = 0;
    int input_frames = 0;
    CameraDesc workspace_camera;
    OrbitCamera camera;
    const auto current_name = [&]() -> std::string {
        return live->ready() ? live->renderer().technique(current).name() : std::string();
    };
    // Tweaks outlive rebuilds: a shader save must not undo the artist's values.
    const auto set_material = [](TechniqueRenderer& technique, const auto& fields) {
        MaterialDesc material = technique.material();
        for (const auto& [field, value] : fields) set_material_field(material, field, value);
        technique.set_material(material);
    };
    const auto reapply_tweaks = [&](TechniqueRenderer& technique) {
        for (const auto& [uniform, value] : tweaks.values_of(technique.name()))
            technique.set_uniform_value(uniform, value);
        set_material(technique, tweaks.values_of(technique.name(), TweakSet::k_material));
    };
    const auto apply_tweaks = [&] {
        if (!live->ready()) return;
        WorkspaceRenderer& renderer = live->renderer();
        for (std::size_t i = 0; i < renderer.technique_count(); ++i) reapply_tweaks(renderer.technique(i));
    };
    // A new renderer starts from the workspace's camera: keep the user's orbit unless the
    // workspace moved its camera.
    const auto adopt_renderer = [&] {
        if (!live->ready()) return;
        WorkspaceRenderer& renderer = live->renderer();
        current = std::min(current, renderer.technique_count() - 1);
        const CameraDesc fresh = renderer.workspace().scene.camera;
        if (!same_camera(fresh, workspace_camera)) {
            workspace_camera = fresh;
            camera = OrbitCamera(fresh);
        }
        renderer.set_camera(camera.desc());
        apply_tweaks();
        std::vector<LightDesc> lights = renderer.workspace().scene.lights;
        light_tweaks.apply(lights);
        renderer.set_lights(std::move(lights));
    };
    adopt_renderer();
    const auto move_camera = [&] {
        if (live->ready()) live->renderer().set_camera(camera.desc());
        ++scene_generation;
        dirty = true;
    };
    const auto show_technique = [&] {
        if (!live->ready()) return;
        const std::string missing = live->missing_list();
        std::fprintf(stderr, "tamarin: technique %s (%zu of %zu)%s%s\n", current_name().c_str(), current + 1,
                     live->renderer().technique_count(), missing.empty() ? "" : "; not drawn until they build: ",
                     missing.c_str());
    };
    window.set_callbacks({[&](Key key) {
                              // Typing into a field of the panel is not a command.
                              if (ui.wants_keyboard()) return;
                              const std::size_t n = live->ready() ? live->renderer().technique_count() : 1;
                              if (key == Key::escape) quit = true;
                              if (key == Key::right || key == Key::space) current = (current + 1) % n;
                              if (key == Key::left) current = (current + n - 1) % n;
                              if (key == Key::right || key == Key::space || key == Key::left) show_technique();
                              if (key == Key::s) screenshot = true;
                              if (key == Key::r) reload = true;
                              if (key == Key::v) toggle_recording = true;
                              ++scene_generation;
                              dirty = true;
                          },
                          [&] { dirty = true; },
                          [&] {
                              input_frames = k_frames_after_input;
                              dirty = true;
                          }});
    window.set_pointer_callbacks({[&](double dx, double dy) {
                                      if (ui.wants_mouse()) return;  // a slider, not the camera
                                      camera.drag(dx, dy);
                                      move_camera();
                                  },
                                  [&](double steps) {
                                      if (ui.wants_mouse()) return;  // scrolling the panel
                                      camera.zoom(steps);
                                      move_camera();
                                  }});
    const auto apply = [&](const LiveUpdate& update, std::chrono::steady_clock::time_point started) {
        if (!update.handled) return;
        ++scene_generation;
        if (update.changed())
            stats.build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
        if (update.reloaded) {
            adopt_renderer();
            saver.adopt(live->renderer().workspace().manifest_text);  // what this renderer was built from
            std::fprintf(stderr, "tamarin: reloaded %s\n", live->renderer().workspace().name.c_str());
        }
        for (std::size_t i : update.rebuilt) {
            reapply_tweaks(live->renderer().technique(i));
            std::fprintf(stderr, "tamarin: rebuilt %s\n", live->renderer().technique(i).name().c_str());
        }
        if (update.changed() && live->ready())
            awaited_write = newest_write(live->renderer().technique(current), saver.manifest());
        dirty = true;  // the title shows the newest error, or none
    };
    const auto handle = [&](const PanelActions& actions) {
        if (actions.pick || !actions.changed.empty() || !actions.material_changed.empty() || !actions.light_changed.empty() ||
            actions.save || actions.overwrite || actions.revert || actions.toggle_pause || actions.step || actions.scrub)
            ++scene_generation;
        if (actions.pick && live->ready()) {
            current = *actions.pick;
            show_technique();
        }
        if (!actions.changed.empty() && live->ready()) {
            TechniqueRenderer& technique = live->renderer().technique(current);
            const auto states = technique.uniform_states();
            for (const auto& [uniform, value] : actions.changed) {
                std::vector<double> original;
                for (const auto& state : states)
                    if (state.name == uniform) original = state.value;
                // The file's value is known only before the first tweak: later states are tweaks.
                for (const auto& [name, kept] : tweaks.originals_of(technique.name()))
                    if (name == uniform) original = kept;
                tweaks.set(technique.name(), uniform, value, original);
                technique.set_uniform_value(uniform, value);
            }
            save_status.clear();
        }
        if (!actions.material_changed.empty() && live->ready()) {
            TechniqueRenderer& technique = live->renderer().technique(current);
            const auto fields = material_fields(technique.material());
            for (const auto& [field, value] : actions.material_changed) {
                std::vector<double> original;
                for (const auto& [name, now] : fields)
                    if (name == field) original = now;
                for (const auto& [name, kept] : tweaks.originals_of(technique.name(), TweakSet::k_material))
                    if (name == field) original = kept;
                tweaks.set(technique.name(), field, value, original, TweakSet::k_material);
            }
            set_material(technique, actions.material_changed);
            save_status.clear();
        }
        if (!actions.light_changed.empty() && live->ready()) {
            WorkspaceRenderer& renderer = live->renderer();
            std::vector<LightDesc> lights = renderer.workspace().scene.lights;
            for (const auto& change : actions.light_changed) {
                if (change.light >= lights.size()) continue;
                LightDesc after = lights[change.light];
                // A value the manifest would refuse (a zero direction) is not taken.
                if (!set_light_field(after, change.field, change.value)) continue;
                light_tweaks.set(change.light, change.field, lights[change.light], after);
                lights[change.light] = after;
            }
            renderer.set_lights(std::move(lights));
            save_status.clear();
        }
        if (actions.save || actions.overwrite) {
            const auto edits = tweaks.edits();
            const bool single_light = live->ready() && live->renderer().workspace().scene.single_light;
            const auto light_edits = light_tweaks.edits(single_light);
            auto saved = saver.save(edits, actions.overwrite, light_edits);
            if (!saved) {
                print_diagnostic(saved.error());
                save_status = format_diagnostic(saved.error());
            } else if (*saved == ManifestSaver::Outcome::conflict) {
                save_conflict = true;
                save_status.clear();
            } else {
                save_conflict = false;
                const std::size_t count = edits.size() + light_edits.size();
                save_status = "saved " + std::to_string(count) + " value" + (count == 1 ? "" : "s") + " into workspace.toml";
                std::fprintf(stderr, "tamarin: %s\n", save_status.c_str());
                tweaks.clear();  // the file holds them now; its reload brings the same values
                light_tweaks.clear();
            }
        }
        if (actions.revert && live->ready()) {
            WorkspaceRenderer& renderer = live->renderer();
            for (std::size_t i = 0; i < renderer.technique_count(); ++i) {
                TechniqueRenderer& technique = renderer.technique(i);
                for (const auto& [uniform, value] : tweaks.originals_of(technique.name()))
                    technique.set_uniform_value(uniform, value);
                set_material(technique, tweaks.originals_of(technique.name(), TweakSet::k_material));
            }
            std::vector<LightDesc> lights = renderer.workspace().scene.lights;
            light_tweaks.revert(lights);
            renderer.set_lights(std::move(lights));
            tweaks.clear();
            light_tweaks.clear();
            // A manifest changed on disk is read again: revert means "as the file says".
            if (save_conflict) reload = true;
            save_conflict = false;
            save_status = "reverted to workspace.toml";
        }
        if (actions.toggle_pause) playback.paused() ? playback.resume(wall()) : playback.pause(wall());
        if (actions.step) playback.step(wall());
        if (actions.toggle_recording) toggle_recording = true;
        if (actions.scrub) playback.scrub(*actions.scrub, wall());
        if (actions.open_in_editor) {
            const auto argv = editor_command(*actions.open_in_editor, std::getenv("VISUAL"), std::getenv("EDITOR"));
            if (auto started = start_editor(argv); !started) {
                print_diagnostic(started.error());
                save_status = format_diagnostic(started.error());
            }
        }
    };

    std::vector<int> fds = live->fds();
    if (stop_fd >= 0) fds.push_back(stop_fd);
    WatchWaker waker(fds, window);
    show_technique();

    // Frame pacing: an animated technique is drawn at most `fps` times a second. present() waits
    // for vsync where the driver does it; where it returns at once (llvmpipe, Xvfb) this cap is
    // what keeps the loop from drawing frames the display never shows.
    const double fps = options.fps > 0.0 ? options.fps
                       : window.refresh_rate() > 0.0 ? window.refresh_rate()
                                                     : k_fallback_refresh_rate;
    const auto frame_period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / fps));
    Clock::time_point next_frame = Clock::now();
    double last_time = 0.0;
    std::uint32_t frame = 0;          // technique renders: the FRAME semantic
    std::uint32_t window_frames = 0;  // the window's, panel-only ones included
    struct ViewportKey {
        const TechniqueRenderer* technique = nullptr;
        PixelRect rect;
        double time = 0.0;  // of a time-dependent technique; 0 for a still one
        std::uint64_t generation = 0;
        bool operator==(const ViewportKey&) const = default;
    };
    ViewportKey shown;          // what the viewport's image was rendered for
    bool shown_valid = false;   // false: nothing yet, or the last render failed
    std::vector<Clock::time_point> recent_frames;  // for fps: the frames of the last second
    std::string last_layout;
    while (!window.should_close() && !quit && !stop_requested()) {
        if (reload) {
            reload = false;
            console_fresh = true;
            const auto started = Clock::now();
            const LiveUpdate update = live->reload_all();
            if (console_fresh) console.clear();
            console_fresh = false;
            apply(update, started);
        }
        bool animate = false;
        const bool time_dependent = live->ready() && live->renderer().technique(current).is_time_dependent() &&
                                    !playback.paused();
        if (recording.active()) dirty = true;  // a recorded frame every loop, not every frame slot
        // A change (key, drag, rebuild) is drawn at once; time alone waits for the next frame slot.
        if (dirty || input_frames > 0 || (time_dependent && Clock::now() >= next_frame)) {
            next_frame = std::max(next_frame + frame_period, Clock::now());
            if (input_frames > 0) --input_frames;
            reap_editors();
            std::string title = "Tamarin — " + live->root().filename().string();
            int w = 0, h = 0;
            window.framebuffer_size(w, h);
            ui.begin_frame();
            const double now = playback.time(wall());
            PanelInput input;
            input.workspace = live->root().filename().string();
            if (live->ready())
                for (std::size_t i = 0; i < live->renderer().technique_count(); ++i)
                    input.techniques.push_back(live->renderer().technique(i).name());
            // Each technique left out says its own error; the console's first error says why
            // the workspace as a whole did not build.
            std::string first_error;
            for (const auto& d : console)
                if (d.severity == Severity::error && first_error.empty()) first_error = format_diagnostic(d);
            for (const auto& name : live->missing_techniques()) {
                const std::string own = live->missing_error(name);
                input.missing.emplace_back(name, own.empty() ? first_error : own);
            }
            if (!live->ready() && input.missing.empty())
                input.missing.emplace_back(input.workspace, first_error.empty() ? "the workspace did not build" : first_error);
            input.current = current;
            input.technique = live->ready() ? &live->renderer().technique(current) : nullptr;
            input.error = live->error_of(current);
            input.console = &console;
            input.stats = stats;
            input.paused = playback.paused();
            input.time = now;
            input.camera = camera.desc();
            if (live->ready()) input.lights = &live->renderer().workspace().scene.lights;
            input.has_tweaks = tweaks.has_changes() || light_tweaks.has_changes();
            input.save_conflict = save_conflict;
            input.save_status = save_status;
            input.recording = recording.active();
            input.recording_status = recording.status();
            handle(panel.draw(input));
            if (!layout_file.empty()) {
                std::string text;
                for (const auto& line : panel.layout()) text += line + "\n";
                if (text != last_layout && write_file_atomically(layout_file, text)) last_layout = text;
            }

            const PixelRect rect = viewport_rect(w, h, panel.width_pixels(ui.framebuffer_scale()));
            clear_window(w, h);
            std::string error = live->error_of(current);
            // A drawn frame completes when the window presents it: its watchdog stage ends there.
            std::optional<watchdog::Stage> frame_stage;
            if (live->ready()) {
                WorkspaceRenderer& renderer = live->renderer();
                TechniqueRenderer& technique = renderer.technique(current);
                animate = technique.is_time_dependent() && !playback.paused();
                const auto cpu_start = Clock::now();
                const FrameTarget& target = viewport.target_for(rect);
                const ViewportKey key{&technique, rect, technique.is_time_dependent() ? now : 0.0, scene_generation};
                if (!shown_valid || shown != key || screenshot || options.screenshot_and_exit) {
                    frame_stage.emplace(watchdog::StageKind::frame, technique.name(), frame);
                    viewport.begin_timing();
                    auto status = technique.render({frame++, now, now - last_time}, target);
                    viewport.end_timing();
                    last_time = now;
                    shown = key;
                    shown_valid = true;
                    if (!status) {
                        print_diagnostic(status.error());
                        if (error.empty()) error = format_diagnostic(status.error());
                        shown_valid = false;  // tried again next frame, not shown as if it were drawn
                    }
                }
                title += " — " + technique.name();
                viewport.present();
                if (std::exchange(toggle_recording, false)) recording.toggle(playback, wall(), rect.width, rect.height);
                recording.record_frame(technique, playback, wall());
                stats.cpu_ms = std::chrono::duration<double, std::milli>(Clock::now() - cpu_start).count();
                stats.gpu_ms = viewport.gpu_milliseconds();
                if (screenshot || options.screenshot_and_exit) {
                    screenshot = false;
                    save(target.read(), screenshots / (technique.name() + "_screenshot.png"));
                    if (options.screenshot_and_exit) {
                        save(viewport.read_window(), screenshots / (technique.name() + "_window.png"));
                        quit = true;
                    }
                }
            }
            ui.render();
            // A provisional rebuild (process_early below) is shown once its burst has settled,
            // which the draw above has mostly waited out; a burst that went on is drawn anew.
            if (live->provisional()) {
                console_fresh = true;  // what settling says (held, or the whole burst's) is new
                const auto later = live->settle();
                const bool said = !console_fresh;
                if (later && console_fresh) console.clear();
                console_fresh = false;
                if (later) {
                    apply(*later, Clock::now());
                    continue;
                }
                if (said) input_frames = std::max(input_frames, 1);  // a frame whose console shows it
            }
            window.set_title(title + (error.empty() ? "" : " — " + first_line(error)));
            window.present();
            frame_stage.reset();
            const auto presented = Clock::now();
            if (awaited_write) {
                // file_clock and system_clock share their epoch's meaning through to_sys.
                const auto written = std::chrono::file_clock::to_sys(*awaited_write);
                stats.save_to_frame_ms =
                    std::chrono::duration<double, std::milli>(std::chrono::system_clock::now() - written).count();
                awaited_write.reset();
            }
            recent_frames.push_back(presented);
            std::erase_if(recent_frames, [&](Clock::time_point t) { return presented - t > std::chrono::seconds(1); });
            stats.fps = static_cast<double>(recent_frames.size());
            ++window_frames;
            dirty = false;
        }
        if (quit) break;
        if (time_dependent || animate) {
            const double until_next = std::chrono::duration<double>(next_frame - Clock::now()).count();
            window.wait_events(until_next > 0.0 ? until_next : 0.0);
        } else if (input_frames > 0) {
            window.wait_events(0.0);
        } else {
            window.wait_events(-1.0);
        }
        if (waker.take()) {
            console_fresh = true;
            const auto started = Clock::now();
            const LiveUpdate update = live->process_early();
            if (update.handled && console_fresh) console.clear();  // a clean change set: no errors left
            console_fresh = false;
            apply(update, started);
            const auto interval = live->wake_interval();
            waker.set_interval(interval ? static_cast<int>(interval->count()) : -1);
            waker.done();
        }
    }
    recording.stop(&playback, wall());
    if (verbose())
        std::fprintf(stderr, "tamarin: %u frames drawn in %.2f s (at most %g per second), %u technique renders\n",
                     window_frames, std::chrono::duration<double>(Clock::now() - start).count(), fps, frame);
    return k_exit_ok;
}

}  // namespace tamarin

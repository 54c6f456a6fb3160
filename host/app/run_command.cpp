// tamarin run: the workspace in a window, following its files. It draws only when something
// changed (a key, the mouse, a damaged window, a rebuilt technique) unless the technique reads
// time, and then at most at the display's rate (or --fps); otherwise it blocks in the window's
// event wait, which a watcher thread interrupts when an inotify descriptor becomes readable.
// All GL and all reloading happen on the main thread.
#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <thread>

#include <epoxy/gl.h>

#include "app/commands.h"
#include "app/live_workspace.h"
#include "app/orbit_camera.h"
#include "app/stop_signal.h"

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

// The window's own pixels (the back buffer, after the blit), top row first.
Image read_window(int width, int height) {
    Image image = make_image(width, height, 3, PixelType::u8, ColorEncoding::srgb);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, image.pixels.data());
    flip_rows(image);
    return image;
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

// First line of an error, for the title bar.
std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

}  // namespace

int run_command(const RunOptions& options) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    const int stop_fd = install_stop_signals();
    const fs::path screenshots =
        options.screenshot_dir.empty() ? default_output(options.session.workspace) : options.screenshot_dir;
    LiveOptions live_options;
    live_options.session = options.session;
    live_options.session.window = true;
    live_options.ignore.push_back(screenshots);
    auto live = LiveWorkspace::open(std::move(live_options));
    if (!live) return k_exit_error;
    if (options.screenshot_and_exit && (!live->ready() || !live->missing_techniques().empty())) return k_exit_error;
    GlBackend& window = live->backend();

    std::size_t current = 0;
    bool dirty = true, screenshot = false, reload = false, quit = false;
    CameraDesc workspace_camera;
    OrbitCamera camera;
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
    };
    adopt_renderer();
    const auto move_camera = [&] {
        if (live->ready()) live->renderer().set_camera(camera.desc());
        dirty = true;
    };
    const auto show_technique = [&] {
        if (!live->ready()) return;
        const std::string missing = live->missing_list();
        std::fprintf(stderr, "tamarin: technique %s (%zu of %zu)%s%s\n", live->renderer().technique(current).name().c_str(),
                     current + 1, live->renderer().technique_count(), missing.empty() ? "" : "; not drawn until they build: ",
                     missing.c_str());
    };
    window.set_callbacks({[&](Key key) {
                              const std::size_t n = live->ready() ? live->renderer().technique_count() : 1;
                              if (key == Key::escape) quit = true;
                              if (key == Key::right || key == Key::space) current = (current + 1) % n;
                              if (key == Key::left) current = (current + n - 1) % n;
                              if (key == Key::right || key == Key::space || key == Key::left) show_technique();
                              if (key == Key::s) screenshot = true;
                              if (key == Key::r) reload = true;
                              dirty = true;
                          },
                          [&] { dirty = true; }});
    window.set_pointer_callbacks({[&](double dx, double dy) {
                                      camera.drag(dx, dy);
                                      move_camera();
                                  },
                                  [&](double steps) {
                                      camera.zoom(steps);
                                      move_camera();
                                  }});
    const auto apply = [&](const LiveUpdate& update) {
        if (!update.handled) return;
        if (update.reloaded) {
            adopt_renderer();
            std::fprintf(stderr, "tamarin: reloaded %s\n", live->renderer().workspace().name.c_str());
        }
        for (std::size_t i : update.rebuilt)
            std::fprintf(stderr, "tamarin: rebuilt %s\n", live->renderer().technique(i).name().c_str());
        dirty = true;  // the title shows the newest error, or none
    };

    std::vector<int> fds = live->fds();
    if (stop_fd >= 0) fds.push_back(stop_fd);
    WatchWaker waker(fds, window);
    show_technique();

    // Frame pacing: an animated technique is drawn at most `fps` times a second. present() waits
    // for vsync where the driver does it; where it returns at once (llvmpipe, Xvfb) this cap is
    // what keeps the loop from drawing frames the display never shows.
    using Clock = std::chrono::steady_clock;
    const double fps = options.fps > 0.0 ? options.fps
                       : window.refresh_rate() > 0.0 ? window.refresh_rate()
                                                     : k_fallback_refresh_rate;
    const auto frame_period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / fps));
    Clock::time_point next_frame = Clock::now();
    const auto start = Clock::now();
    double last_time = 0.0;
    std::uint32_t frame = 0;
    while (!window.should_close() && !quit && !stop_requested()) {
        if (reload) {
            reload = false;
            apply(live->reload_all());
        }
        bool animate = false;
        const bool time_dependent = live->ready() && live->renderer().technique(current).is_time_dependent();
        // A change (key, drag, rebuild) is drawn at once; time alone waits for the next frame slot.
        if (dirty || (time_dependent && Clock::now() >= next_frame)) {
            next_frame = std::max(next_frame + frame_period, Clock::now());
            std::string title = "Tamarin — " + live->root().filename().string();
            int w = 0, h = 0;
            window.framebuffer_size(w, h);
            glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
            glDisable(GL_FRAMEBUFFER_SRGB);  // the target already holds encoded values
            glViewport(0, 0, w, h);
            glClearColor(0, 0, 0, 1);
            glClear(GL_COLOR_BUFFER_BIT);
            std::string error = live->error_of(current);
            if (live->ready()) {
                WorkspaceRenderer& renderer = live->renderer();
                TechniqueRenderer& technique = renderer.technique(current);
                animate = technique.is_time_dependent();
                const double now = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                auto status = technique.render({frame++, now, now - last_time}, renderer.target());
                last_time = now;
                if (!status) {
                    print_diagnostic(status.error());
                    if (error.empty()) error = format_diagnostic(status.error());
                }
                title += " — " + technique.name();
                glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
                glDisable(GL_FRAMEBUFFER_SRGB);
                renderer.target().blit_to_default(w, h);
                if (screenshot || options.screenshot_and_exit) {
                    screenshot = false;
                    save(renderer.target().read(), screenshots / (technique.name() + "_screenshot.png"));
                    if (options.screenshot_and_exit) {
                        save(read_window(w, h), screenshots / (technique.name() + "_window.png"));
                        quit = true;
                    }
                }
            }
            window.set_title(title + (error.empty() ? "" : " — " + first_line(error)));
            window.present();
            dirty = false;
        }
        if (quit) break;
        if (time_dependent || animate) {
            const double until_next = std::chrono::duration<double>(next_frame - Clock::now()).count();
            window.wait_events(until_next > 0.0 ? until_next : 0.0);
        } else {
            window.wait_events(-1.0);
        }
        if (waker.take()) {
            apply(live->process());
            const auto interval = live->wake_interval();
            waker.set_interval(interval ? static_cast<int>(interval->count()) : -1);
            waker.done();
        }
    }
    if (verbose())
        std::fprintf(stderr, "tamarin: %u frames drawn in %.2f s (at most %g per second)\n", frame,
                     std::chrono::duration<double>(Clock::now() - start).count(), fps);
    return k_exit_ok;
}

}  // namespace tamarin

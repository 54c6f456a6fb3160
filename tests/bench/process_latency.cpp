// Save → result through real Tamarin processes (part of reload_latency_bench, label bench), the
// two latencies of issue 17 item 3, each against its floor measured in the same run:
//   watch: save → the new PNG on disk: a `tamarin watch --out DIR` process; the end is the
//          IN_MOVED_TO of frame_0000.png in DIR (the atomic rename a reader waits for).
//   run:   save → the new frame on screen: a `tamarin run` process under X; the end is the first
//          XGetImage of a block of the viewport (mid-height, at the window's right edge: the
//          panel is on the left) that differs from what it showed before the save. The X
//          server's pixels are what the user sees, so no self-report of the process is trusted;
//          the block is small (one round trip, ~0.1 ms) and polled every 1 ms: every 0.2 ms,
//          the poll and the X server's answers took enough of this 2-core machine to slow the
//          measured process by 4–6 ms (measured); 1 ms adds at most 1 ms (0.5 on average) to
//          each latency, never removes any.
// Floors, in this process, on its own copy of the same workspace and shader (so that the watched
// processes see none of its writes): plan (read + #include), compile and link (`replace_
// technique`), one frame (draw and read-back into a kept image), and for watch the PNG encode at
// the fastest level. llvmpipe compiles at the first draw, so "frame" holds most of the compile.
// Goals: floor + 5 ms, the settle window included. Saves alternate with floor runs so that load
// hits both alike; each save writes new bytes and alternates the tint, so that the content hash
// cannot skip it and the screen must change.
#include "process_latency.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/inotify.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

#include "live/live_workspace.h"
#include "image/png_codec.h"

// Last: Xlib's macros (Status, None, Bool …) would rename Tamarin's names.
#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

extern char** environ;

namespace tamarin::bench {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double ms_between(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

double percentile(std::vector<double> values, double p) {
    if (values.empty()) return NAN;
    std::sort(values.begin(), values.end());
    const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(values.size())));
    return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

// The technique's fragment shader, save `k`: the checker tinted red or blue in turn.
std::string tint_shader(const std::string& nonce, int k) {
    const char* tint = k % 2 ? "vec3(1.0, 0.35, 0.35)" : "vec3(0.35, 0.35, 1.0)";
    return std::string("#version 450 core\n// process latency bench: save ") + nonce + " " + std::to_string(k) +
           "\nin vec2 v_texcoord;\nuniform sampler2D tex;\nout vec4 frag_color;\n"
           "void main() { frag_color = vec4(texture(tex, v_texcoord).rgb * " + tint + ", 1.0); }\n";
}

void write_workspace(const fs::path& dir, const std::string& shader) {
    fs::create_directories(dir);
    std::ofstream(dir / "workspace.toml")
        << "# Written by reload_latency_bench: one static basic_texture technique, its fragment\n"
           "# shader in this folder.\n"
           "[scene]\nclear_color = [0.02, 0.02, 0.03, 1.0]\n"
           "[scene.mesh]\nkind = \"cube\"\nradius = 1.2\n"
           "[scene.transform]\nrotate = [25, 35, 0]\n"
           "[[technique]]\nplugin = \"basic_texture\"\nname = \"tint\"\nfragment = \"tint.frag\"\n"
           "[technique.textures]\ntex = { generate = \"checker\", size = 256, cells = 8 }\n"
           "[replay]\nsize = [512, 512]\n";
    std::ofstream(dir / "tint.frag", std::ios::binary) << shader;
}

// Close after write, as most editors save; returns when close() has returned.
Clock::time_point save(const fs::path& file, const std::string& bytes) {
    const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    const bool ok = fd >= 0 && ::write(fd, bytes.data(), bytes.size()) == static_cast<ssize_t>(bytes.size());
    if (fd < 0 || ::close(fd) != 0 || !ok) {
        std::fprintf(stderr, "bench: cannot write %s\n", file.c_str());
        std::exit(2);
    }
    return Clock::now();
}

// A child whose stdout goes to /dev/null and stderr to `log`.
struct Child {
    pid_t pid = -1;
    fs::path log;
    ~Child() {
        if (pid <= 0) return;
        ::kill(pid, SIGTERM);
        int status = 0;
        ::waitpid(pid, &status, 0);
    }
    void fail(const std::string& what) const {
        std::ifstream in(log);
        std::stringstream text;
        text << in.rdbuf();
        std::fprintf(stderr, "bench: %s\n--- its stderr:\n%s\n", what.c_str(), text.str().c_str());
        std::exit(2);
    }
};

void spawn(Child& child, const std::vector<std::string>& args) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, child.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int failed = posix_spawn(&child.pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (failed) {
        child.pid = -1;
        std::fprintf(stderr, "bench: cannot start %s\n", argv[0]);
        std::exit(2);
    }
}

bool exited(const Child& child) {
    int status = 0;
    return ::waitpid(child.pid, &status, WNOHANG) == child.pid;
}

// The floor of one save: the same work called directly, on this process's own copy.
struct Floor {
    std::vector<double> compile_link, frame, encode;
};

class FloorRunner {
public:
    FloorRunner(const fs::path& workspace, const fs::path& plugin_dir) : m_shader(workspace / "tint.frag") {
        LiveOptions options;
        options.session.workspace = workspace;
        options.session.plugin_dirs = {plugin_dir};
        m_live = LiveWorkspace::open(options);
        if (!m_live || !m_live->ready()) {
            std::fprintf(stderr, "bench: the floor's workspace %s did not build\n", workspace.c_str());
            std::exit(2);
        }
    }
    void measure(const std::string& shader, Floor& floor) {
        save(m_shader, shader);
        const TechniqueDesc entry = m_live->renderer().technique(0).plan().entry;
        const auto start = Clock::now();
        auto plan = plan_technique(entry, m_live->renderer().workspace(), m_live->plugins(), m_live->library());
        Diagnostics report;
        if (!plan || !m_live->renderer().replace_technique(0, std::move(*plan), report)) fail("rebuild");
        const auto built = Clock::now();
        if (!m_live->renderer().render_image_into(0, FrameInfo{}, m_image)) fail("frame");
        const auto drawn = Clock::now();
        if (!detail::encode_png(m_image, 1)) fail("encode");
        const auto encoded = Clock::now();
        floor.compile_link.push_back(ms_between(start, built));
        floor.frame.push_back(ms_between(built, drawn));
        floor.encode.push_back(ms_between(drawn, encoded));
    }
    std::string device() { return m_live->backend().description(); }

private:
    [[noreturn]] static void fail(const char* what) {
        std::fprintf(stderr, "bench: the floor's %s failed\n", what);
        std::exit(2);
    }
    fs::path m_shader;
    std::unique_ptr<LiveWorkspace> m_live;
    Image m_image;  // kept, as the least the work needs: fresh frame memory would fault in
};

// Waits up to `timeout` for IN_MOVED_TO of `name`; the moment it was read, or nothing.
std::optional<Clock::time_point> wait_for_rename(int inotify_fd, const std::string& name, std::chrono::milliseconds timeout) {
    const auto deadline = Clock::now() + timeout;
    alignas(inotify_event) char buffer[4096];
    for (;;) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
        if (left <= 0) return std::nullopt;
        pollfd fd{inotify_fd, POLLIN, 0};
        if (::poll(&fd, 1, static_cast<int>(left)) <= 0) continue;
        const ssize_t n = ::read(inotify_fd, buffer, sizeof buffer);
        const auto now = Clock::now();
        for (ssize_t at = 0; at < n;) {
            const auto* event = reinterpret_cast<const inotify_event*>(buffer + at);
            if ((event->mask & IN_MOVED_TO) && event->len && name == event->name) return now;
            at += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
        }
    }
}

void drain(int inotify_fd) {
    char buffer[4096];
    while (::read(inotify_fd, buffer, sizeof buffer) > 0) {
    }
}

// [SECTION] The window: found by _NET_WM_PID (GLFW sets it), read with XGetImage.

// The window belongs to `tamarin run`'s worker, a child of the process we started (the watchdog's
// supervisor, core/watchdog.h), or to that process itself under --no-watchdog.
bool started_by(pid_t owner, pid_t pid) {
    if (owner == pid) return true;
    std::ifstream stat("/proc/" + std::to_string(owner) + "/stat");
    std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    const std::size_t name_end = text.rfind(')');  // the name may hold spaces and parentheses
    if (name_end == std::string::npos) return false;
    char state = 0;
    int parent = 0;
    return std::sscanf(text.c_str() + name_end + 1, " %c %d", &state, &parent) == 2 && parent == pid;
}

Window find_window(Display* display, Window root, pid_t pid, Atom pid_atom) {
    Window parent = 0, *children = nullptr;
    unsigned count = 0;
    if (!XQueryTree(display, root, &root, &parent, &children, &count)) return 0;
    Window found = 0;
    for (unsigned i = 0; i < count && !found; ++i) {
        Atom type = 0;
        int format = 0;
        unsigned long items = 0, after = 0;
        unsigned char* data = nullptr;
        if (XGetWindowProperty(display, children[i], pid_atom, 0, 1, False, XA_CARDINAL, &type, &format, &items,
                               &after, &data) == Success && data) {
            if (items == 1 && started_by(static_cast<pid_t>(*reinterpret_cast<unsigned long*>(data)), pid))
                found = children[i];
            XFree(data);
        }
        if (!found) found = find_window(display, children[i], pid, pid_atom);
    }
    if (children) XFree(children);
    return found;
}

// The pixels of a small block of the viewport, as the X server holds them: mid-height, near the
// right edge (the panel is on the left); the bench's cube covers it.
std::vector<std::uint32_t> viewport_block(Display* display, Window window, int width, int height) {
    constexpr int k_size = 6;
    XImage* image = XGetImage(display, window, width - 2 * k_size, height / 2 - k_size / 2, k_size, k_size,
                              AllPlanes, ZPixmap);
    std::vector<std::uint32_t> pixels;
    if (!image) return pixels;
    for (int y = 0; y < k_size; ++y)
        for (int x = 0; x < k_size; ++x) pixels.push_back(static_cast<std::uint32_t>(XGetPixel(image, x, y)));
    XDestroyImage(image);
    return pixels;
}

struct Row {
    const char* path;
    std::vector<double> latency;
    double floor = 0;
    std::string floor_parts;
    std::vector<double> paired;  // each save's latency minus the floor run right after it
};

// Each save against the floor measured right after it: load that comes and goes (a build on
// the other core) hits both alike, so the median of these differences is steadier than the
// difference of the two medians.
std::vector<double> paired_differences(const std::vector<double>& latency, const std::vector<double>& floors) {
    std::vector<double> paired;
    for (std::size_t i = 0; i < latency.size() && i < floors.size(); ++i) paired.push_back(latency[i] - floors[i]);
    return paired;
}

void print_rows(const std::vector<Row>& rows, int saves, const std::string& device) {
    std::printf("\nSave → result through Tamarin processes, %d saves each (close after write), settle 5 ms, "
                "MESA_SHADER_CACHE_DISABLE=%s, one 512² basic_texture cube; %s\n\n",
                saves, std::getenv("MESA_SHADER_CACHE_DISABLE"), device.c_str());
    std::printf("| path | Tamarin p50 ms | p90 ms | floor ms | floor parts (p50 ms) | goal ms (floor + 5) | "
                "p50 − floor ms | paired p50 (p25–p75) ms | paired p50 within goal |\n"
                "|---|---:|---:|---:|---|---:|---:|---:|---|\n");
    for (const Row& r : rows) {
        const double p50 = percentile(r.latency, 0.5), paired = percentile(r.paired, 0.5);
        std::printf("| %s | %.1f | %.1f | %.1f | %s | %.1f | %.1f | %.1f (%.1f–%.1f) | %s |\n", r.path, p50,
                    percentile(r.latency, 0.9), r.floor, r.floor_parts.c_str(), r.floor + 5.0, p50 - r.floor, paired,
                    percentile(r.paired, 0.25), percentile(r.paired, 0.75), paired <= 5.0 ? "yes" : "no");
    }
    std::printf("\n(paired: each save's latency minus the floor run right after it; the goal is paired p50 ≤ 5 ms)\n");
}

}  // namespace

int measure_process_latency(const ProcessLatencyOptions& options) {
    const fs::path scratch = options.scratch;
    const std::string nonce = std::to_string(::getpid()) + "-" + std::to_string(Clock::now().time_since_epoch().count());
    const std::string plugins = options.plugin_dir.string();
    const fs::path floor_ws = scratch / "floor_ws";
    write_workspace(floor_ws, tint_shader(nonce + "-floor", 0));
    FloorRunner floor_runner(floor_ws, options.plugin_dir);
    int counter = 0;

    std::vector<Row> rows;
    // watch: save → PNG on disk.
    {
        const fs::path ws = scratch / "watch_ws", out = scratch / "watch_out";
        write_workspace(ws, tint_shader(nonce, counter++));
        fs::create_directories(out / "tint");
        const int inotify_fd = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
        if (inotify_fd < 0 || ::inotify_add_watch(inotify_fd, (out / "tint").c_str(), IN_MOVED_TO) < 0) {
            std::fprintf(stderr, "bench: inotify on %s failed\n", (out / "tint").c_str());
            return 2;
        }
        Child watch;
        watch.log = scratch / "watch.log";
        spawn(watch, {options.tamarin.string(), "watch", ws.string(), "--out", out.string(), "--plugin-path", plugins});
        if (!wait_for_rename(inotify_fd, "frame_0000.png", std::chrono::seconds(60)))
            watch.fail("`tamarin watch` wrote no first frame within 60 s");
        std::this_thread::sleep_for(std::chrono::milliseconds(200));  // its "watching" setup is done
        drain(inotify_fd);
        Floor floor;
        Row row{"`watch`: save → PNG on disk", {}, 0, {}, {}};
        for (int k = 0; k < options.saves; ++k) {
            const std::string shader = tint_shader(nonce, counter++);
            const auto saved = save(ws / "tint.frag", shader);
            const auto written = wait_for_rename(inotify_fd, "frame_0000.png", std::chrono::seconds(20));
            if (!written) watch.fail("no new frame_0000.png within 20 s of a save");
            row.latency.push_back(ms_between(saved, *written));
            std::this_thread::sleep_for(std::chrono::milliseconds(50));  // each starts on a quiet machine
            floor_runner.measure(shader, floor);
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            drain(inotify_fd);
        }
        if (exited(watch)) watch.fail("`tamarin watch` exited during the benchmark");
        ::close(inotify_fd);
        const double cl = percentile(floor.compile_link, 0.5), fr = percentile(floor.frame, 0.5),
                     en = percentile(floor.encode, 0.5);
        std::vector<double> sums;
        for (std::size_t i = 0; i < floor.frame.size(); ++i)
            sums.push_back(floor.compile_link[i] + floor.frame[i] + floor.encode[i]);
        row.floor = percentile(sums, 0.5);
        row.paired = paired_differences(row.latency, sums);
        char parts[128];
        std::snprintf(parts, sizeof parts, "compile+link %.1f, frame %.1f, encode %.1f", cl, fr, en);
        row.floor_parts = parts;
        rows.push_back(std::move(row));
    }

    // run: save → new frame on screen.
    if (options.window) {
        const char* display_name = std::getenv("DISPLAY");
        Display* display = display_name && *display_name ? XOpenDisplay(nullptr) : nullptr;
        if (!display) {
            std::fprintf(stderr, "bench: `run` needs an X display (DISPLAY=%s); start Xvfb or pass --no-window\n",
                         display_name ? display_name : "");
            return 2;
        }
        const fs::path ws = scratch / "run_ws";
        write_workspace(ws, tint_shader(nonce, counter++));
        Child run;
        run.log = scratch / "run.log";
        // 380 screen pixels of panel (artist_panel.h) beside a 512² viewport, the floor's frame size.
        spawn(run, {options.tamarin.string(), "run", ws.string(), "--plugin-path", plugins, "--size", "892x512",
                    "--screenshots", (scratch / "run_shots").string()});
        const Atom pid_atom = XInternAtom(display, "_NET_WM_PID", False);
        Window window = 0;
        XWindowAttributes attributes{};
        std::vector<std::uint32_t> shown;
        // Ready: the window is mapped and the block has held still for 300 ms.
        for (auto start = Clock::now(), still = start;; std::this_thread::sleep_for(std::chrono::milliseconds(20))) {
            if (exited(run)) run.fail("`tamarin run` exited before its window showed");
            if (Clock::now() - start > std::chrono::seconds(60)) run.fail("no steady `tamarin run` window within 60 s");
            if (!window) window = find_window(display, DefaultRootWindow(display), run.pid, pid_atom);
            if (!window || !XGetWindowAttributes(display, window, &attributes) || attributes.map_state != IsViewable)
                continue;
            const auto block = viewport_block(display, window, attributes.width, attributes.height);
            if (block.empty() || block != shown) {
                shown = block;
                still = Clock::now();
            } else if (Clock::now() - still > std::chrono::milliseconds(300)) {
                break;
            }
        }
        Floor floor;
        Row row{"`run`: save → new frame on screen", {}, 0, {}, {}};
        for (int k = 0; k < options.saves; ++k) {
            const std::string shader = tint_shader(nonce, counter++);
            const auto saved = save(ws / "tint.frag", shader);
            for (;;) {
                const auto block = viewport_block(display, window, attributes.width, attributes.height);
                const auto now = Clock::now();
                if (!block.empty() && block != shown) {
                    row.latency.push_back(ms_between(saved, now));
                    shown = block;
                    break;
                }
                if (now - saved > std::chrono::seconds(20)) run.fail("the window did not change within 20 s of a save");
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
            }
            // Let the frame settle (a second, identical frame may follow), then note what shows.
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            floor_runner.measure(shader, floor);
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            shown = viewport_block(display, window, attributes.width, attributes.height);
        }
        if (exited(run)) run.fail("`tamarin run` exited during the benchmark");
        XCloseDisplay(display);
        std::vector<double> sums;
        for (std::size_t i = 0; i < floor.frame.size(); ++i) sums.push_back(floor.compile_link[i] + floor.frame[i]);
        row.floor = percentile(sums, 0.5);
        row.paired = paired_differences(row.latency, sums);
        char parts[128];
        std::snprintf(parts, sizeof parts, "compile+link %.1f, frame %.1f", percentile(floor.compile_link, 0.5),
                      percentile(floor.frame, 0.5));
        row.floor_parts = parts;
        rows.push_back(std::move(row));
    }
    print_rows(rows, options.saves, floor_runner.device());
    return 0;
}

}  // namespace tamarin::bench

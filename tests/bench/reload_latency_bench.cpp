// Hot-reload latency (label bench; never part of the default run). For every technique of the
// seed workspaces, N saves of its first fragment shader in each of two styles (close after
// write, and write a temporary then rename it over), each save new bytes so that the content
// hash cannot skip it, with Mesa's shader cache off so that every compile is paid. Latency: from the close() or
// rename() returning to the new frame complete (glReadPixels of the rebuilt technique's frame
// has returned, which implies glFinish), through the reload engine exactly as `tamarin watch`
// uses it (inotify, settle window, content hash, dependency lookup, re-plan, compile, link, draw).
// The floor, measured in the same run on the same context: the same technique's re-plan
// (read + #include), compile, link, draw and read-back, called directly. Overhead = p50 − floor.
// Then, through real `tamarin watch` and `tamarin run` processes, save → PNG on disk and save →
// new frame on screen against their floors (process_latency.cpp; `run` needs DISPLAY).
//
//   reload_latency_bench [--saves N] [--settle MS] [--process-saves N] [--no-window]
//                        [--no-in-process]
#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "live/live_workspace.h"
#include "process_latency.h"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace tamarin;

namespace {

const char* const k_workspaces[] = {"basic_texture", "multitexture", "sphere_map", "cube_map"};

double ms_since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double percentile(std::vector<double> values, double p) {
    if (values.empty()) return NAN;
    std::sort(values.begin(), values.end());
    const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(values.size())));
    return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

std::string read_text(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

bool write_fd(const fs::path& file, const std::string& bytes) {
    const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) return false;
    const bool ok = ::write(fd, bytes.data(), bytes.size()) == static_cast<ssize_t>(bytes.size());
    return ::close(fd) == 0 && ok;
}

enum class Style { close_after_write, rename_over };

// Saves and returns the moment the save is done: close() or rename() has returned.
Clock::time_point save(const fs::path& file, const std::string& bytes, Style style) {
    if (style == Style::close_after_write) {
        if (!write_fd(file, bytes)) std::exit(2);
        return Clock::now();
    }
    const fs::path temp = file.parent_path() / ("." + file.filename().string() + ".tmp-bench");
    if (!write_fd(temp, bytes)) std::exit(2);
    if (std::rename(temp.c_str(), file.c_str()) != 0) std::exit(2);
    return Clock::now();
}

// Blocks on the watchers (as watch does) until a change set rebuilds technique `i`.
bool wait_for_rebuild(LiveWorkspace& live, std::size_t i) {
    std::vector<pollfd> fds;
    for (int fd : live.fds()) fds.push_back({fd, POLLIN, 0});
    for (int rounds = 0; rounds < 1000; ++rounds) {
        if (::poll(fds.data(), fds.size(), 10000) <= 0) return false;
        const LiveUpdate update = live.update();
        if (update.failed) return false;
        if (update.reloaded || std::count(update.rebuilt.begin(), update.rebuilt.end(), i)) return true;
    }
    return false;
}

struct Row {
    std::string workspace, technique, style;
    double p50 = 0, p95 = 0, floor = 0;
    double paired = 0;  // p50 of each save's latency minus the floor run of the same round
};

}  // namespace

int main(int argc, char** argv) {
    int saves = 30, process_saves = 20;
    int settle_ms = -1;
    bool window = true, in_process = true;
    for (int a = 1; a < argc; ++a) {
        const bool value = a + 1 < argc;
        if (std::strcmp(argv[a], "--saves") == 0 && value) saves = std::max(1, std::atoi(argv[++a]));
        else if (std::strcmp(argv[a], "--settle") == 0 && value) settle_ms = std::max(0, std::atoi(argv[++a]));
        else if (std::strcmp(argv[a], "--process-saves") == 0 && value) process_saves = std::max(1, std::atoi(argv[++a]));
        else if (std::strcmp(argv[a], "--no-window") == 0) window = false;
        else if (std::strcmp(argv[a], "--no-in-process") == 0) in_process = false;
        else {
            std::fprintf(stderr, "bench: unknown argument %s\n", argv[a]);
            return 2;
        }
    }
    // Mesa's on-disk shader cache may answer a save whose code it compiled before (a new comment
    // is not new code), and writes what it misses, which costs more than llvmpipe's compile of
    // these programs: off, every save and every floor pay exactly one full compile. Run with
    // MESA_SHADER_CACHE_DISABLE=false to measure with the cache.
    ::setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
    // Private copies: the benchmark saves into the shader library and the workspaces.
    char pattern[] = "/tmp/tamarin-bench-XXXXXX";
    if (!::mkdtemp(pattern)) return 2;
    const fs::path scratch = fs::canonical(pattern);
    const fs::path source{TAMARIN_SOURCE_DIR};
    fs::copy(source / "shaders", scratch / "shaders", fs::copy_options::recursive);

    FileWatcherOptions watch;
    if (settle_ms >= 0) {
        watch.settle = std::chrono::milliseconds(settle_ms);
        watch.settle_limit = std::max(watch.settle_limit, watch.settle);
    }
    std::vector<Row> rows;
    std::string device;
    for (const char* name : k_workspaces) {
        if (!in_process) break;
        fs::copy(source / "workspaces" / name, scratch / name, fs::copy_options::recursive);
        LiveOptions options;
        options.session.workspace = scratch / name;
        options.library = ShaderLibrary{{scratch / "shaders"}};
        options.watch = watch;
        auto live = LiveWorkspace::open(options);
        if (!live || !live->ready()) {
            std::fprintf(stderr, "bench: %s did not build\n", name);
            return 2;
        }
        device = live->backend().description();
        // Unique across runs too, so that no cache may answer a save.
        const std::string nonce = std::to_string(::getpid()) + "-" +
                                  std::to_string(Clock::now().time_since_epoch().count());
        int counter = 0;
        for (std::size_t i = 0; i < live->renderer().technique_count(); ++i) {
            const std::string technique = live->renderer().technique(i).name();
            const fs::path shader = live->renderer().technique(i).plan().passes[0].fragment.dependencies.at(0);
            const std::string original = read_text(shader);
            std::vector<double> latency[2], floor;
            for (int k = 0; k < saves; ++k) {
                for (Style style : {Style::close_after_write, Style::rename_over}) {
                    const auto saved = save(shader, original + "\n// save " + nonce + " " + std::to_string(++counter) + "\n", style);
                    if (!wait_for_rebuild(*live, i)) {
                        std::fprintf(stderr, "bench: %s/%s: no rebuild after a save\n", name, technique.c_str());
                        return 2;
                    }
                    if (!live->renderer().render_image(i, FrameInfo{})) return 2;
                    latency[static_cast<int>(style)].push_back(ms_since(saved));
                }
                // The floor: new bytes again (no cache hit), the same work called directly.
                save(shader, original + "\n// floor " + nonce + " " + std::to_string(++counter) + "\n", Style::close_after_write);
                const TechniqueDesc entry = live->renderer().technique(i).plan().entry;
                const auto start = Clock::now();
                auto plan = plan_technique(entry, live->renderer().workspace(), live->plugins(), live->library());
                Diagnostics report;
                if (!plan || !live->renderer().replace_technique(i, std::move(*plan), report)) return 2;
                if (!live->renderer().render_image(i, FrameInfo{})) return 2;
                floor.push_back(ms_since(start));
                // The watcher saw that save too: let it rebuild (untimed) before the next one.
                if (!wait_for_rebuild(*live, i)) return 2;
            }
            save(shader, original, Style::close_after_write);
            wait_for_rebuild(*live, i);
            const double floor_p50 = percentile(floor, 0.5);
            for (Style style : {Style::close_after_write, Style::rename_over}) {
                const auto& values = latency[static_cast<int>(style)];
                // Load that comes and goes (a build beside) hits a round's saves and floor alike.
                std::vector<double> paired;
                for (std::size_t k = 0; k < values.size() && k < floor.size(); ++k) paired.push_back(values[k] - floor[k]);
                rows.push_back({name, technique, style == Style::close_after_write ? "close" : "rename",
                                percentile(values, 0.5), percentile(values, 0.95), floor_p50, percentile(paired, 0.5)});
            }
        }
    }

    if (in_process) {
        std::printf("Reload latency, %d saves per style per technique, settle %d ms, "
                    "MESA_SHADER_CACHE_DISABLE=%s; %s\n\n",
                    saves, static_cast<int>(watch.settle.count()), std::getenv("MESA_SHADER_CACHE_DISABLE"),
                    device.c_str());
        std::printf("| workspace | technique | save | p50 ms | p95 ms | floor ms | overhead ms | paired overhead p50 ms |\n");
        std::printf("|---|---|---|---:|---:|---:|---:|---:|\n");
        for (const Row& r : rows)
            std::printf("| %s | %s | %s | %.1f | %.1f | %.1f | %.1f | %.1f |\n", r.workspace.c_str(), r.technique.c_str(),
                        r.style.c_str(), r.p50, r.p95, r.floor, r.p50 - r.floor, r.paired);
        std::fflush(stdout);
    }

    bench::ProcessLatencyOptions process;
    process.tamarin = TAMARIN_EXECUTABLE;
    process.plugin_dir = TAMARIN_PLUGIN_DIR;
    process.scratch = scratch / "processes";
    process.saves = process_saves;
    process.window = window;
    const int status = bench::measure_process_latency(process);
    std::error_code ec;
    fs::remove_all(scratch, ec);
    return status;
}

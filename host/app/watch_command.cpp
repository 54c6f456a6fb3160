// tamarin watch: the reload engine without a window. The first build writes every technique's
// image, as replay's frame 0 (a technique that does not build is named and skipped until it
// does); then each change set that builds rewrites the images of the techniques it rebuilt, and
// each failure prints its diagnostics and leaves the images alone.
// Idle, it blocks in poll() on the watchers and the stop signal; nothing polls on a timer.
#include <malloc.h>
#include <poll.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <algorithm>

#include "app/commands.h"
#include "app/live_workspace.h"
#include "app/stop_signal.h"
#include "core/file_access.h"
#include "core/process_memory.h"
#include "gl/object_census.h"
#include "manifest/load_workspace.h"

namespace tamarin {

namespace fs = std::filesystem;

fs::path frame_file(const fs::path& out, const std::string& technique, int frame, ImageFormat format) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.%s", frame, format == ImageFormat::exr ? "exr" : "png");
    return out / technique / name;
}

fs::path default_output(const fs::path& workspace) {
    std::error_code ec;
    const fs::path folder = fs::weakly_canonical(fs::absolute(resolve_manifest(workspace).folder, ec), ec);
    return fs::path("out") / folder.filename();
}

namespace {

// Renders technique `i` as frame 0 into `image` (kept between saves: fresh frame memory costs a
// page fault per page); prints why not.
bool render_frame(LiveWorkspace& live, std::size_t i, Image& image) {
    if (auto rendered = live.renderer().render_image_into(i, FrameInfo{0, 0.0, 0.0}, image); !rendered) {
        print_diagnostic(rendered.error());
        return false;
    }
    return true;
}

// Writes technique `i`'s rendered `image` atomically; prints the path, or why not.
bool save_frame(LiveWorkspace& live, const fs::path& out, std::size_t i, const Image& image) {
    WorkspaceRenderer& renderer = live.renderer();
    const fs::path file = frame_file(out, renderer.technique(i).name(), 0, renderer.workspace().replay.format);
    if (auto saved = save_image(image, file,
                                SaveOptions{renderer.workspace().replay.png_compression, renderer.workspace().replay.exr_half});
        !saved) {
        print_diagnostic(saved.error());
        return false;
    }
    std::printf("%s\n", file.string().c_str());
    return true;
}

// The figures a long session must keep flat (watch --stats; the soak test reads them).
void print_stats(int change_sets) {
    std::size_t fds = 0;
    std::error_code ec;
    for (auto it = fs::directory_iterator("/proc/self/fd", ec); !ec && it != fs::directory_iterator(); it.increment(ec))
        ++fds;
    const struct mallinfo2 heap = ::mallinfo2();
    std::fprintf(stderr, "tamarin: stats after %d change sets: resident %zu KiB, heap %zu KiB, fds %zu, GL %s\n",
                 change_sets, resident_kib(),
                 (heap.uordblks + heap.hblkhd) / 1024, fds > 0 ? fds - 1 : 0, gl::count_objects().text().c_str());
}

}  // namespace

int watch_command(const WatchOptions& options) {
    // Line-buffered even into a pipe: whoever reads our output sees each image as it is written.
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    const int stop_fd = install_stop_signals();
    if (stop_fd < 0) {
        std::fprintf(stderr, "tamarin: error: cannot install the signal handlers: %s\n", std::strerror(errno));
        return k_exit_error;
    }

    LiveOptions live_options;
    live_options.session = options.session;
    live_options.session.window = false;
    if (options.settle_ms >= 0) {
        live_options.watch.settle = std::chrono::milliseconds(options.settle_ms);
        live_options.watch.settle_limit = std::max(live_options.watch.settle_limit, live_options.watch.settle);
    }
    const fs::path out = options.out.empty() ? default_output(options.session.workspace) : options.out;
    // Our own images are not changes, so an output folder that holds the workspace would hide
    // every save; one inside it (ws/out) is fine.
    {
        std::error_code ec;
        const fs::path real_workspace = fs::weakly_canonical(resolve_manifest(options.session.workspace).folder, ec);
        const fs::path real_out = fs::weakly_canonical(out, ec);
        if (!ec && is_within(real_workspace, real_out)) {
            std::fprintf(stderr,
                         "tamarin: error: --out %s holds the workspace %s: what is written there is not watched, so "
                         "no save would be noticed; write the images beside the workspace or into a folder inside "
                         "it (--out %s)\n",
                         out.string().c_str(), real_workspace.string().c_str(), (real_workspace / "out").string().c_str());
            return k_exit_error;
        }
    }
    live_options.ignore.push_back(out);
    auto live = LiveWorkspace::open(std::move(live_options));
    if (!live) return k_exit_error;

    Image frame;  // reused by every write
    // Renders and writes the techniques an update built. A provisional update (see
    // LiveWorkspace::process_early) settles after the first render, which hides the settle
    // window, and before anything is written: a burst that went on is drawn as it ended.
    const auto write = [&](LiveUpdate update) {
        for (;;) {
            std::vector<std::size_t> techniques = update.rebuilt;
            if (update.reloaded) {
                techniques.clear();
                for (std::size_t i = 0; live->ready() && i < live->renderer().technique_count(); ++i)
                    techniques.push_back(i);
            }
            const bool first = !techniques.empty() && render_frame(*live, techniques.front(), frame);
            if (auto later = live->settle()) {
                update = *later;
                continue;
            }
            if (first) save_frame(*live, out, techniques.front(), frame);
            for (std::size_t k = 1; k < techniques.size(); ++k)
                if (render_frame(*live, techniques[k], frame)) save_frame(*live, out, techniques[k], frame);
            if (update.reloaded) {
                const std::string missing = live->missing_list();
                if (!missing.empty()) std::fprintf(stderr, "tamarin: not drawn until they build: %s\n", missing.c_str());
            }
            return;
        }
    };
    const auto write_all = [&] {
        LiveUpdate all;
        all.handled = all.reloaded = true;
        write(all);
    };
    if (live->ready()) write_all();
    else std::fprintf(stderr, "tamarin: the workspace does not build yet; waiting for a change\n");
    if (options.stats_every > 0) print_stats(0);
    std::string folders;
    for (const auto& folder : live->watched_folders())
        folders += (folders.empty() ? "" : ", ") + display_path(folder);
    std::fprintf(stderr, "tamarin: watching %s (Ctrl-C stops)\n", folders.c_str());

    int handled = 0;
    std::vector<pollfd> fds;
    for (int fd : live->fds()) fds.push_back({fd, POLLIN, 0});
    fds.push_back({stop_fd, POLLIN, 0});
    while (!stop_requested()) {
        const auto interval = live->wake_interval();
        const int ready = ::poll(fds.data(), fds.size(), interval ? static_cast<int>(interval->count()) : -1);
        if (ready < 0 && errno != EINTR) {
            std::fprintf(stderr, "tamarin: error: poll: %s\n", std::strerror(errno));
            return k_exit_error;
        }
        if (stop_requested()) break;
        const LiveUpdate update = live->process_early();
        if (!update.handled) continue;
        write(update);
        ++handled;
        if (options.stats_every > 0 && handled % options.stats_every == 0) print_stats(handled);
        if (options.exit_after > 0 && handled >= options.exit_after) break;
    }
    return k_exit_ok;
}

}  // namespace tamarin

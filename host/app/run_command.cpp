// tamarin run: the workspace in a window, following its files (window/window_app.h is the
// controller). What stays here is the loop: draw what is due, then block in the window's event
// wait, which input, the frame clock or the watcher thread ends. All GL and all reloading happen
// on the main thread.
#include <cstdio>
#include <cstdlib>

#include "app/commands.h"
#include "app/frame_output_flags.h"
#include "core/process_signals.h"
#include "window/watch_waker.h"
#include "window/window_app.h"

namespace tamarin {

namespace fs = std::filesystem;

int run_command(const RunOptions& options) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    const int stop_fd = signals::install_stop_signals();
    WindowAppOptions window;
    window.session = options.session;
    window.screenshots =
        options.screenshot_dir.empty() ? default_output(options.session.workspace) : options.screenshot_dir;
    // Tests and automation: where the panel put its controls, rewritten after each frame.
    const char* layout_env = std::getenv("TAMARIN_PANEL_LAYOUT");
    window.layout_file = layout_env && *layout_env ? fs::path(layout_env) : fs::path();
    window.screenshot_and_exit = options.screenshot_and_exit;
    window.fps = options.fps;
    window.recording = options.recording;
    if (window.recording.file.empty()) window.recording.file = window.screenshots / "recording.mp4";
    auto app = WindowApp::open(std::move(window));
    if (!app) return k_exit_error;

    std::vector<int> fds = app->live().fds();
    if (stop_fd >= 0) fds.push_back(stop_fd);
    WatchWaker waker(fds, app->window());
    while (!app->quit() && !signals::stop_requested()) {
        app->tick();
        if (app->quit()) break;
        app->window().wait_events(app->wait_seconds());
        if (waker.take()) {
            app->on_files_changed();
            const auto interval = app->live().wake_interval();
            waker.set_interval(interval ? static_cast<int>(interval->count()) : -1);
            waker.done();
        }
    }
    app->stop_recording();
    if (verbose()) app->print_summary();
    return k_exit_ok;
}

// The command's row (main.cpp): its flags, bound to the options run_run() reads.
namespace {
RunOptions g_run;
std::string g_run_size;
}  // namespace

void add_run_options(CLI::App& command) {
    add_session_options(command, g_run.session, g_run_size);
    command.add_option("--screenshots", g_run.screenshot_dir, "Folder for screenshots (key S)");
    command.add_option("--fps", g_run.fps, "Most frames per second an animated shader is drawn at (default: the display's rate)")
        ->check(CLI::Range(1.0, 1000.0));
    add_recording_options(command, g_run.recording);
    command.add_flag("--screenshot-and-exit", g_run.screenshot_and_exit,
                     "Save the first frame and the window's pixels to the screenshot folder, then quit");
}

int run_run(const StageReporter& stages) {
    if (!complete_session(g_run.session, g_run_size, stages)) return k_exit_error;
    return run_command(g_run);
}

}  // namespace tamarin

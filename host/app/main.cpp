// tamarin: shader hot-reload plugin host. Subcommands: replay (headless images), run (window),
// watch (headless images rewritten on every save), plugins and describe (what the plugin path
// offers), new-plugin (a plugin folder that builds), bench, report merge (shards into one
// report), devices (the EGL devices), help, version.
#include <cmath>
#include <cstdio>
#include <regex>

#include <CLI/CLI.hpp>

#include "app/command_line_hints.h"
#include "app/commands.h"
#include "app/scale_options.h"
#include "core/watchdog.h"
#include "tamarin/plugin.h"

namespace {

bool parse_size(const std::string& text, int& width, int& height) {
    static const std::regex size_re(R"((\d{1,5})x(\d{1,5}))");
    std::smatch m;
    if (!std::regex_match(text, m, size_re)) return false;
    width = std::stoi(m[1]);
    height = std::stoi(m[2]);
    return width > 0 && height > 0 && width <= 8192 && height <= 8192;
}

void add_session_options(CLI::App& command, tamarin::SessionOptions& session, std::string& size,
                         bool workspace_positional = true) {
    if (workspace_positional)
        command.add_option("workspace", session.workspace, "Workspace folder (with workspace.toml)")->required();
    command.add_option("--technique,-t", session.technique, "Only this technique (by name)");
    command.add_option("--size", size, "Output size WxH (overrides [replay] size)");
    command.add_option("--plugin-path", session.plugin_dirs,
                       "Folder searched for plugins before the default path");
}

// The watchdog's budgets (core/watchdog.h), on every command that compiles and draws.
struct WatchdogFlags {
    // Seconds on the command line; the defaults are the Budgets' own.
    double compile_seconds = std::chrono::duration<double>(tamarin::watchdog::Budgets{}.compile).count();
    double frame_seconds = std::chrono::duration<double>(tamarin::watchdog::Budgets{}.frame).count();
    std::size_t memory_mib = 0;  // 0 = watchdog::default_memory_mib()
    bool disabled = false;

    tamarin::watchdog::Budgets budgets() const {
        using std::chrono::milliseconds;
        return {!disabled, milliseconds(static_cast<long long>(compile_seconds * 1000)),
                milliseconds(static_cast<long long>(frame_seconds * 1000)), memory_mib};
    }
};

void add_watchdog_options(CLI::App& command, WatchdogFlags& flags) {
    command.add_option("--compile-timeout", flags.compile_seconds,
                       "Seconds a technique may take to build (compile, link, load its textures) before it is "
                       "stopped and left out")
        ->capture_default_str()
        ->check(CLI::Range(0.05, 86400.0));
    command.add_option("--frame-timeout", flags.frame_seconds,
                       "Seconds one frame may take to draw and read back before its technique is stopped and "
                       "left out")
        ->capture_default_str()
        ->check(CLI::Range(0.05, 86400.0));
    command.add_option("--memory-limit", flags.memory_mib,
                       "MiB of resident memory a build or frame may reach before its technique is stopped and left "
                       "out (default 4096, or 3/4 of physical memory when less)")
        ->check(CLI::Range(std::size_t{64}, std::size_t{1} << 24));
    command.add_flag("--no-watchdog", flags.disabled,
                     "Run in one process, without the watchdog's budgets (e.g. under a debugger)");
}

int tamarin_main(int argc, char** argv);

}  // namespace

// The last line of defence: a C++ exception that escaped a command (a bug, or memory exhausted)
// is one error line and exit code 2, never std::terminate's abort.
int main(int argc, char** argv) {
    try {
        return tamarin_main(argc, argv);
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "tamarin: error: out of memory\n");
    } catch (const std::exception& e) {
        std::fprintf(stderr, "tamarin: error: internal error: %s\n", e.what());
    }
    return tamarin::k_exit_error;
}

namespace {

int tamarin_main(int argc, char** argv) {
    // Line by line even into a pipe, so stdout and stderr lines interleave in the order written.
    std::setvbuf(stdout, nullptr, _IOLBF, 0);

    CLI::App app{"Tamarin: a shader hot-reload plugin host"};
    app.require_subcommand(1);
    const std::string version = std::string("tamarin ") + TAMARIN_VERSION + " (plugin ABI " +
                                std::to_string(TAM_PLUGIN_ABI_VERSION) + ")";
    app.set_version_flag("--version", version);
    bool verbose = false;
    app.add_flag("--verbose,-v", verbose, "Also print notes");
    CLI::App* help_cmd = app.add_subcommand("help", "Show this help, or a command's: tamarin help replay");
    std::string help_topic;
    help_cmd->add_option("command", help_topic, "Command to explain");
    CLI::App* version_cmd = app.add_subcommand("version", "Print the version");

    WatchdogFlags watchdog;
    tamarin::ReplayOptions replay;
    std::string replay_size;
    CLI::App* replay_cmd = app.add_subcommand("replay", "Render a workspace offscreen to images");
    replay_cmd->add_option("workspace", replay.workspaces, "Workspace folders (with workspace.toml), or --suite");
    add_session_options(*replay_cmd, replay.session, replay_size, false);
    add_watchdog_options(*replay_cmd, watchdog);
    replay_cmd->add_option("--out,-o", replay.out, "Output folder (default out/<workspace>)");
    replay_cmd->add_option("--frames", replay.frames, "Frame count (overrides [replay] frames)")
        ->check(CLI::Range(1, 100000));
    replay_cmd->add_option("--png-compression", replay.png_compression,
                           "PNG compression level 0..9, fastest to smallest as zlib's (overrides [replay] png_compression; default 1, the fastest)")
        ->check(CLI::Range(0, 9));
    replay_cmd->add_option("--compare", replay.compare, "Folder of golden images to compare with");
    replay_cmd->add_option("--tolerance", replay.tolerance,
                           "Largest per-channel difference allowed, in [0, 1] (default 1.5/255)")
        ->check(CLI::Validator(
            [](const std::string& text) -> std::string {
                // CLI::Range lets NaN through (every comparison with it is false).
                const double value = std::strtod(text.c_str(), nullptr);
                return std::isfinite(value) && value >= 0 && value <= 1 ? "" : "expected a number in [0, 1]";
            },
            "in [0, 1]"));
    replay_cmd->add_option("--report", replay.reports,
                           "Write the comparison as JSON (FILE.json) or JUnit XML (FILE.xml); repeatable");
    auto* update_goldens = replay_cmd->add_option(
        "--update-goldens", replay.update_goldens, "Write the rendered frames into this folder as the goldens");
    update_goldens->excludes(replay_cmd->get_option("--compare"));
    tamarin::FlipFlags flip_flags;
    tamarin::add_scale_options(*replay_cmd, replay, flip_flags);

    tamarin::RunOptions run;
    std::string run_size;
    CLI::App* run_cmd = app.add_subcommand("run", "Show a workspace in a window");
    add_session_options(*run_cmd, run.session, run_size);
    add_watchdog_options(*run_cmd, watchdog);
    run_cmd->add_option("--screenshots", run.screenshot_dir, "Folder for screenshots (key S)");
    run_cmd->add_option("--fps", run.fps,
                        "Most frames per second an animated shader is drawn at (default: the display's rate)")
        ->check(CLI::Range(1.0, 1000.0));
    run_cmd->add_flag("--screenshot-and-exit", run.screenshot_and_exit,
                      "Save the first frame and the window's pixels to the screenshot folder, then quit");

    tamarin::WatchOptions watch;
    std::string watch_size;
    CLI::App* watch_cmd = app.add_subcommand(
        "watch", "Render a workspace offscreen, then again on every change to its files");
    add_session_options(*watch_cmd, watch.session, watch_size);
    add_watchdog_options(*watch_cmd, watchdog);
    watch_cmd->add_option("--out,-o", watch.out, "Output folder (default out/<workspace>)");
    watch_cmd->add_option("--exit-after", watch.exit_after,
                          "Quit after this many change sets (default: at SIGINT or SIGTERM)")
        ->check(CLI::Range(0, 1000000));
    watch_cmd->add_option("--settle", watch.settle_ms,
                          "Milliseconds of quiet that end a burst of file events (default 5)")
        ->check(CLI::Range(0, 10000));
    watch_cmd->add_option("--stats", watch.stats_every,
                          "Print resident memory, heap, open files and live GL objects at start and every N change sets")
        ->check(CLI::Range(1, 1000000));

    tamarin::BenchCommandOptions bench;
    std::string bench_size;
    CLI::App* bench_cmd = app.add_subcommand("bench", "Speed against error for every technique and knob");
    bench_cmd->add_option("workspaces", bench.workspaces, "Workspaces to measure (default: workspaces/gallery)");
    bench_cmd->add_flag("--quick", bench.quick, "Fewer knob values, frames and pixels (well under a minute)");
    bench_cmd->add_option("--out,-o", bench.out, "Report folder (default out/bench)");
    bench_cmd->add_option("--size", bench_size, "Frame size WxH (default 256x256, 128x128 with --quick)");
    bench_cmd->add_option("--frames", bench.frames, "Timed frames per configuration")->check(CLI::Range(1, 10000));
    bench_cmd->add_option("--plugin-path", bench.plugin_dirs, "Folder searched for plugins first");
    add_watchdog_options(*bench_cmd, watchdog);

    tamarin::PluginsOptions plugins;
    CLI::App* plugins_cmd = app.add_subcommand("plugins", "List the plugins on the plugin path");
    plugins_cmd->add_option("--plugin-path", plugins.plugin_dirs, "Extra folder searched first");
    plugins_cmd->add_flag("--verbose,-v", plugins.verbose,
                          "Also print each plugin's path, passes, uniforms, textures and reference shading");
    tamarin::PluginsOptions describe;
    CLI::App* describe_cmd = app.add_subcommand("describe", "Print one plugin's path, passes, uniforms and textures");
    describe_cmd->add_option("plugin", describe.only, "Plugin name")->required();
    describe_cmd->add_option("--plugin-path", describe.plugin_dirs, "Extra folder searched first");
    describe.verbose = true;
    tamarin::NewPluginOptions new_plugin;
    CLI::App* new_plugin_cmd = app.add_subcommand("new-plugin", "Write a complete plugin folder that builds and replays");
    new_plugin_cmd->add_option("name", new_plugin.name, "Plugin name, [a-z][a-z0-9_]*")->required();
    new_plugin_cmd->add_option("dir", new_plugin.dir, "Folder to create (default ./NAME)");

    tamarin::ImportOptions import_options;
    std::string import_media;
    CLI::App* import_cmd = app.add_subcommand("import", "Turn a RenderMonkey .rfx or Shader Designer .gdp project into a workspace");
    import_cmd->add_option("project", import_options.project, "The .rfx or .gdp file")->required();
    import_cmd->add_option("--out", import_options.out, "Workspace folder to create (default ./NAME)");
    import_cmd->add_option("--media", import_media, "RenderMonkey's Examples/Media folder, for its models and textures");
    import_cmd->add_flag("--replace", import_options.replace, "Replace the --out folder if it exists");

    CLI::App* report_cmd = app.add_subcommand("report", "Work with replay reports: tamarin report merge SHARD.json…");
    report_cmd->require_subcommand(1);
    tamarin::ReportMergeOptions merge;
    CLI::App* merge_cmd = tamarin::add_report_merge_command(*report_cmd, merge);
    CLI::App* devices_cmd = app.add_subcommand("devices", "List the EGL devices (GPUs and Mesa's software device) for --device");

    if (auto hint = tamarin::unknown_word_hint(app, argc, argv)) {
        std::fprintf(stderr, "tamarin: error: %s\n", hint->c_str());
        return tamarin::k_exit_error;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : tamarin::k_exit_error;
    }
    if (version_cmd->parsed()) {
        std::printf("%s\n", version.c_str());
        return tamarin::k_exit_ok;
    }
    if (help_cmd->parsed()) {
        CLI::App* topic = help_topic.empty() ? &app : nullptr;
        if (!topic) {
            try {
                topic = app.get_subcommand(help_topic);
            } catch (const CLI::OptionNotFound&) {
                std::fprintf(stderr, "tamarin: error: no command named '%s' (see tamarin --help)\n",
                             help_topic.c_str());
                return tamarin::k_exit_error;
            }
        }
        // App::help() on the top level would describe the parsed subcommand, i.e. "help" itself.
        const std::string name = topic == &app ? "tamarin" : "tamarin " + topic->get_name();
        std::printf("%s", topic->get_formatter()->make_help(topic, name, CLI::AppFormatMode::Normal).c_str());
        return tamarin::k_exit_ok;
    }

    tamarin::set_verbose(verbose);
    for (auto [command, size, session] :
         {std::tuple{replay_cmd, &replay_size, &replay.session},
          std::tuple{run_cmd, &run_size, &run.session},
          std::tuple{watch_cmd, &watch_size, &watch.session}}) {
        if (command->parsed() && !size->empty() && !parse_size(*size, session->width, session->height)) {
            std::fprintf(stderr, "tamarin: error: --size: expected WxH with each side 1..8192, got '%s'\n",
                         size->c_str());
            return tamarin::k_exit_error;
        }
    }
    if (bench_cmd->parsed()) {
        if (!bench_size.empty() && !parse_size(bench_size, bench.width, bench.height)) {
            std::fprintf(stderr, "tamarin: error: --size: expected WxH with each side 1..8192, got '%s'\n",
                         bench_size.c_str());
            return tamarin::k_exit_error;
        }
        return tamarin::watchdog::run_supervised(watchdog.budgets(), [&] { return tamarin::bench_command(bench); });
    }
    if (replay_cmd->parsed() && !tamarin::finish_scale_options(replay, flip_flags)) return tamarin::k_exit_error;
    if (replay_cmd->parsed())
        return tamarin::watchdog::run_supervised(watchdog.budgets(), [&] { return tamarin::replay_command(replay); });
    if (run_cmd->parsed())
        return tamarin::watchdog::run_supervised(watchdog.budgets(), [&] { return tamarin::run_command(run); });
    if (watch_cmd->parsed())
        return tamarin::watchdog::run_supervised(watchdog.budgets(), [&] { return tamarin::watch_command(watch); });

    if (import_cmd->parsed()) {
        if (!import_media.empty()) import_options.media = import_media;
        return tamarin::import_command(import_options);
    }
    if (describe_cmd->parsed()) return tamarin::plugins_command(describe);
    if (merge_cmd->parsed()) return tamarin::report_merge_command(merge);
    if (devices_cmd->parsed()) return tamarin::devices_command();
    if (new_plugin_cmd->parsed()) return tamarin::new_plugin_command(new_plugin);
    return tamarin::plugins_command(plugins);
}

}  // namespace

// tamarin bench: speed against error for every technique and knob, written as CSV, Markdown
// and a PNG plot with the Pareto front.
#include <cstdio>

#include "app/commands.h"
#include "core/data_dirs.h"
#include "bench/bench_report.h"

namespace tamarin {

int bench_command(const BenchCommandOptions& options) {
    BenchOptions bench;
    bench.workspaces = options.workspaces;
    if (bench.workspaces.empty()) bench.workspaces.push_back(builtin_workspace_dir() / "gallery");
    bench.plugin_dirs = options.plugin_dirs;
    bench.quick = options.quick;
    bench.width = options.width;
    bench.height = options.height;
    bench.frames = options.frames;
    bench.stages = options.stages;

    GlContextRequest request;
    request.profile = GlProfile::compatibility;  // workspaces may hold the thesis's GLSL 1.10
    auto backend = platform::create_backend(platform::BackendKind::headless, request);
    if (!backend) {
        print_diagnostic(backend.error());
        return k_exit_error;
    }
    (*backend)->make_current();
    auto report = run_bench(bench, (*backend)->description());
    if (!report) {
        print_diagnostic(report.error());
        return k_exit_error;
    }
    auto written = write_bench_report(*report, options.out.empty() ? std::filesystem::path("out/bench") : options.out);
    if (!written) {
        print_diagnostic(written.error());
        return k_exit_error;
    }
    for (const auto& file : *written) std::printf("%s\n", file.string().c_str());
    return k_exit_ok;
}

// The command's row (main.cpp): its flags, bound to the options run_bench_command() reads.
namespace {
BenchCommandOptions g_bench;
std::string g_bench_size;
}  // namespace

void add_bench_options(CLI::App& command) {
    command.add_option("workspaces", g_bench.workspaces, "Workspaces to measure (default: workspaces/gallery)");
    command.add_flag("--quick", g_bench.quick, "Fewer knob values, frames and pixels (well under a minute)");
    command.add_option("--out,-o", g_bench.out, "Report folder (default out/bench)");
    add_size_option(command, g_bench_size, "Frame size WxH (default 256x256, 128x128 with --quick)");
    command.add_option("--frames", g_bench.frames, "Timed frames per configuration")->check(CLI::Range(1, 10000));
    add_plugin_path_option(command, g_bench.plugin_dirs);
}

int run_bench_command(const StageReporter& stages) {
    g_bench.stages = stages;
    if (!parse_size(g_bench_size, g_bench.width, g_bench.height)) return k_exit_error;
    return bench_command(g_bench);
}

}  // namespace tamarin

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

    GlContextRequest request;
    request.profile = GlProfile::compatibility;  // workspaces may hold the thesis's GLSL 1.10
    auto backend = create_headless_backend(request);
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

}  // namespace tamarin

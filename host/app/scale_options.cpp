#include "app/scale_options.h"

#include <cmath>
#include <cstdio>

namespace tamarin {

void add_scale_options(CLI::App& replay, ReplayOptions& options, FlipFlags& flip) {
    replay.add_option("--suite", options.suite,
                      "Suite file (TOML: workspaces = [\"folder\", …]) replayed with the workspaces given");
    replay.add_option("--shard", options.shard,
                      "Replay only shard K of N (K/N, from 0) of the suite's (workspace, technique, frame) work, or "
                      "'auto' from Slurm's, GitLab's or TAMARIN_SHARD_INDEX/_COUNT variables");
    replay.add_option("--shard-timings", options.shard_timings,
                      "JSON report of an earlier run: shards are balanced by its seconds per frame (default: by count)");
    replay.add_option("--expectations", options.expectations,
                      "TOML file of expected failures and known flakes (technique, frame, device, reason)");
    replay.add_flag("!--no-rerun", options.rerun_failures,
                    "Do not run an unexpected failure once more to tell a flake from a failure");
    replay.add_flag("--goldens-per-device", options.goldens_per_device,
                    "--update-goldens writes under DIR/<device key>/ (see tamarin devices)");
    replay.add_option("--device", options.device, "EGL device to render on: N (tamarin devices) or auto");
    replay.add_flag("!--no-progress", options.progress, "No progress lines (done, left, time left) on stderr");
    replay.add_option("--metric", flip.metric, "How frames are judged: tolerance (per channel) or flip (perceptual)")
        ->check(CLI::IsMember({"tolerance", "flip"}));
    replay.add_option("--flip-threshold", flip.thresholds.mean,
                      "--metric flip: the largest mean FLIP error a frame may have")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 1.0));
    replay.add_option("--max-abs-diff", flip.thresholds.max_abs,
                      "--metric flip: the guard beside the mean, the largest per-channel difference in [0, 1]")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 1.0));
    replay.add_option("--flip-ppd", flip.thresholds.pixels_per_degree,
                      "--metric flip: pixels per degree of the viewer (default: 0.7 m from a 0.7 m wide 4K monitor)")
        ->capture_default_str()
        ->check(CLI::Range(1.0, 1000.0));
    replay.add_option("--flip-percentiles", flip.percentiles,
                      "--metric flip: percentiles of the error map to report (default 50 95 99)")
        ->check(CLI::Range(0.0, 100.0));
}

bool finish_scale_options(ReplayOptions& options, const FlipFlags& flip) {
    if (flip.metric != "flip") return true;
    if (!options.compare) {
        std::fprintf(stderr, "tamarin: error: --metric flip judges a comparison: it needs --compare GOLDEN\n");
        return false;
    }
    options.flip = flip.thresholds;
    if (!flip.percentiles.empty()) options.flip->percentiles = flip.percentiles;
    return true;
}

CLI::App* add_report_merge_command(CLI::App& report, ReportMergeOptions& options) {
    CLI::App* merge = report.add_subcommand(
        "merge", "Merge the shards' JSON reports into the summary, verdicts and exit code of one run");
    merge->add_option("shards", options.shards, "The shards' JSON reports (replay --shard … --report FILE.json)")
        ->required();
    merge->add_option("--json", options.json, "Write the merged report as JSON");
    merge->add_option("--junit", options.junit, "Write the merged report as JUnit XML");
    return merge;
}

}  // namespace tamarin

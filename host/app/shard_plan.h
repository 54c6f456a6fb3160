// Which slice of a suite's work one process runs: `--shard K/N`, or `--shard auto` from the
// scheduler's variables (Slurm job arrays, GitLab `parallel:`, a GitHub Actions matrix), and the
// partition of the (workspace, technique, frame) work items into N shards, balanced by the
// seconds an earlier run's report measured when given, else by count. No GL.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/expected.h"

namespace tamarin {

struct ShardSpec {
    int index = 0;  // 0-based
    int count = 1;
    std::string source;  // where it came from: "--shard 2/4", "SLURM_ARRAY_TASK_ID=2 …"
};

// "K/N" with 0 <= K < N <= 100000, or an error saying what was expected.
Expected<ShardSpec> parse_shard(const std::string& text);

// `--shard auto`: Slurm (SLURM_ARRAY_TASK_ID with SLURM_ARRAY_TASK_COUNT, or with
// SLURM_ARRAY_TASK_MIN/_MAX), GitLab (CI_NODE_INDEX, 1-based, and CI_NODE_TOTAL), then the
// convention documented for a GitHub Actions matrix (TAMARIN_SHARD_INDEX, 0-based, and
// TAMARIN_SHARD_COUNT, set from strategy.job-index and strategy.job-total). `environment`
// returns null for an unset variable (std::getenv by default).
using EnvironmentLookup = std::function<const char*(const char*)>;
Expected<ShardSpec> shard_from_environment(const EnvironmentLookup& environment);

// "gallery/cube_map/frame_0003": how timings name a work item.
std::string work_item_key(const std::string& workspace, const std::string& technique, int frame);

// Seconds per work item key ("workspace/technique/frame_NNNN") from the JSON report of an
// earlier run (`replay --report` or `report merge --json`).
Expected<std::map<std::string, double>> load_timings(const std::filesystem::path& report);

// Contiguous partition of `costs` (in suite order) into `count` shards: returns each item's
// shard. Items stay in order, so a shard opens as few workspaces as it can. Cuts fall where
// the running total is nearest to k·total/count, so every shard's cost is within the largest
// item's cost of total/count: |shard − total/count| <= max item. Equal costs give shards whose
// sizes differ by at most one item.
std::vector<int> partition_work(const std::vector<double>& costs, int count);

}  // namespace tamarin

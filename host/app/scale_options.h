// The command-line flags of replay at scale (suites, shards, expectations, the FLIP metric,
// devices) and of `report merge`, declared beside the commands they feed.
#pragma once

#include <CLI/CLI.hpp>

#include "app/commands.h"

namespace tamarin {

struct FlipFlags {
    std::string metric = "tolerance";
    FlipThresholds thresholds;
    std::vector<double> percentiles;
};

void add_scale_options(CLI::App& replay, ReplayOptions& options, FlipFlags& flip);
// After parsing: the metric's thresholds into `options`; false (after saying why) when invalid.
bool finish_scale_options(ReplayOptions& options, const FlipFlags& flip);

CLI::App* add_report_merge_command(CLI::App& report, ReportMergeOptions& options);

}  // namespace tamarin

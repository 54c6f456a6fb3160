// Save → PNG on disk (`tamarin watch`) and save → new frame on screen (`tamarin run`), measured
// through real processes against their in-process floors (process_latency.cpp).
#pragma once

#include <filesystem>

namespace tamarin::bench {

struct ProcessLatencyOptions {
    std::filesystem::path tamarin;     // the executable
    std::filesystem::path plugin_dir;  // where basic_texture is
    std::filesystem::path scratch;     // a private folder for the workspaces and outputs
    int saves = 20;
    bool window = true;                // false: no `run` row (no X display needed)
};

// Prints the table; 0, or 2 when a latency could not be measured (with the reason on stderr).
int measure_process_latency(const ProcessLatencyOptions& options);

}  // namespace tamarin::bench

// tamarin bench: for each technique and each of its quality knobs, the time per frame and the
// error against the double-precision reference, plus the cost of rendering what a scene does
// not need. Timings are reported, never asserted.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "bench/reference_renderer.h"
#include "core/stage_reporter.h"
#include "reference/error_metrics.h"

namespace tamarin {

struct BenchOptions {
    std::vector<std::filesystem::path> workspaces;
    std::vector<std::filesystem::path> plugin_dirs;
    bool quick = false;      // fewer knob values, frames and pixels: well under a minute
    int width = 0, height = 0;  // 0 = 256 (128 quick)
    int frames = 0;             // timed frames per configuration; 0 = 30 (5 quick)
    StageReporter stages;       // the watchdog's: each configuration's build and frames are its stages
};

struct BenchPoint {
    std::string workspace, technique, knob, value;
    std::string family;       // the plugin's family of techniques, else the technique: its own front
    // Frames are timed in 5 consecutive blocks: the fastest block's mean frame time (the
    // estimate: load only adds time), and the median and slowest blocks' (the noise).
    double best_ms = 0.0, block_median_ms = 0.0, block_worst_ms = 0.0;
    bool gpu_timer = false;   // GL_TIME_ELAPSED; else wall clock around glFinish
    bool scored = false;      // the plugin has reference shading
    FrameError error;
};

// Rendering only what a scene needs, against rendering everything every frame.
struct NeedsPoint {
    std::string what;
    double with_value = 0.0, without_value = 0.0;
    std::string unit;  // "ms", "uploads", "bytes"
    std::string with_detail, without_detail;
};

struct BenchReport {
    std::string device;
    std::vector<BenchPoint> points;
    std::vector<NeedsPoint> needs;
};

// Needs a current GL context (compatibility profile: the workspaces may hold GLSL 1.10).
// Progress goes to stderr, one line per configuration.
Expected<BenchReport> run_bench(const BenchOptions& options, const std::string& device);

}  // namespace tamarin

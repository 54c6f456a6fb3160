// What `replay --compare` found, frame by frame, and the machine-readable reports a CI job gates
// on: JSON (--report FILE.json) and JUnit XML (--report FILE.xml), one test case per technique
// and frame.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/expected.h"

namespace tamarin {

enum class FrameOutcome {
    ok,              // within tolerance
    mismatch,        // compared, over tolerance
    missing_golden,  // no golden image to compare with
    error,           // the technique did not build or render, or the golden could not be read
    // With --expectations and reruns (replay_suite.h):
    flake,             // failed, then passed when run again; or a known flake that failed
    expected_failure,  // failed as the expectations file says it does
    unexpected_pass    // the expectations file says it fails, and it passed: update the file
};

const char* outcome_name(FrameOutcome outcome);

struct FrameComparison {
    std::string workspace;         // "" = the report's own (one workspace)
    long item = -1;                // position in the whole suite's work, for merging shards
    std::string device;            // the device key it was rendered on (device_info.h)
    std::string technique;
    int frame = 0;
    FrameOutcome outcome = FrameOutcome::ok;
    std::filesystem::path image;   // what replay wrote ("" when nothing was rendered)
    std::filesystem::path golden;
    std::filesystem::path diff;    // the difference image of a mismatch, else ""
    double max_error = 0, rmse = 0, psnr = 0;  // psnr is +inf for identical images
    std::uint64_t failing_pixels = 0, pixel_count = 0;
    std::string message;           // why it failed, for mismatch, missing_golden and error
    double seconds = 0;            // render + write + compare
    // --metric flip: the mean and percentiles of the FLIP error map, and its heat map
    // (frame_NNNN.flip.png) beside a failing frame.
    bool has_flip = false;
    double flip_mean = 0;
    std::vector<std::pair<double, double>> flip_percentiles;  // (percentile, value)
    std::filesystem::path heatmap;
    std::string expectation;       // the expectations file's reason, for flake / expected failure
};

// How frames were judged, stated in the report.
struct CompareMetric {
    bool flip = false;               // false: per-channel tolerance only
    double flip_mean_threshold = 0;  // the mean FLIP error a frame may reach
    double max_abs_guard = 0;        // and the largest per-channel difference, beside it
    double pixels_per_degree = 0;
};

// The renderer that made the frames (GL_VENDOR, GL_RENDERER, GL_VERSION) and the key goldens
// per device are filed under.
struct DeviceRecord {
    std::string key, vendor, renderer, version;
};

struct CompareReport {
    std::string workspace;
    double tolerance = 0;
    std::vector<FrameComparison> frames;
    CompareMetric metric;
    DeviceRecord device;
    // Sharded runs (--shard K/N): which slice this is, of how many work items, and a
    // fingerprint of the suite's work list, so `report merge` can tell shards of one suite.
    int shard_index = 0, shard_count = 0;  // count 0: not sharded
    long suite_items = -1;                 // -1: not recorded
    std::string suite_fingerprint;
    int exit_code = -1;                    // the exit code the run gave; -1: not recorded

    int count(FrameOutcome outcome) const;
    // "compare: 12 frames of 9 techniques: 11 ok, 1 mismatch, 0 missing golden, 0 error"
    std::string summary() const;
    // 0 when every frame passed (flakes and expected failures included), 1 for a mismatch, a
    // missing golden or an unexpected pass, 2 for an error.
    int verdict_exit_code() const;

private:
    std::string expectation_summary() const;
};

std::string report_json(const CompareReport& report);
// The inverse of report_json, for `report merge` and --shard-timings; errors name the file.
Expected<CompareReport> read_report_json(const std::filesystem::path& file);
std::string report_junit(const CompareReport& report);

// Writes `report` to `file` atomically, as JSON for .json and JUnit XML for .xml.
Status write_report(const CompareReport& report, const std::filesystem::path& file);
// The format a --report file name asks for, or an error naming the accepted extensions.
Status check_report_name(const std::filesystem::path& file);

}  // namespace tamarin

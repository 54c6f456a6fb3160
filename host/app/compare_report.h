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
    error            // the technique did not build or render, or the golden could not be read
};

const char* outcome_name(FrameOutcome outcome);

struct FrameComparison {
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
};

struct CompareReport {
    std::string workspace;
    double tolerance = 0;
    std::vector<FrameComparison> frames;

    int count(FrameOutcome outcome) const;
    // "compare: 12 frames of 9 techniques: 11 ok, 1 mismatch, 0 missing golden, 0 error"
    std::string summary() const;
};

std::string report_json(const CompareReport& report);
std::string report_junit(const CompareReport& report);

// Writes `report` to `file` atomically, as JSON for .json and JUnit XML for .xml.
Status write_report(const CompareReport& report, const std::filesystem::path& file);
// The format a --report file name asks for, or an error naming the accepted extensions.
Status check_report_name(const std::filesystem::path& file);

}  // namespace tamarin

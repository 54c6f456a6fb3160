#include "app/compare_report.h"

#include <cmath>
#include <cstdio>
#include <set>

#include "core/atomic_file.h"
#include "core/quoted_string.h"

namespace tamarin {

namespace fs = std::filesystem;

namespace {

std::string number(double value) {
    if (!std::isfinite(value)) return value > 0 ? "inf" : (value < 0 ? "-inf" : "nan");
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", value);
    return text;
}

// JSON has no infinity: an exact match's PSNR is null.
std::string json_number(double value) { return std::isfinite(value) ? number(value) : "null"; }

std::string json_string(const std::string& text) { return quoted_string(text); }

std::string json_path(const fs::path& path) { return path.empty() ? "null" : json_string(path.string()); }

// Attribute and text content alike; control characters other than tab and newline are not
// allowed in XML 1.0 at all, so they become '?'.
std::string xml_escape(const std::string& text) {
    std::string out;
    for (const unsigned char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\n': out += "&#10;"; break;
        default: out += (c < 0x20 && c != '\t') ? '?' : static_cast<char>(c);
        }
    }
    return out;
}

std::string frame_name(int frame) {
    char name[24];
    std::snprintf(name, sizeof name, "frame_%04d", frame);
    return name;
}

std::string metrics_text(const FrameComparison& f) {
    std::string text = "max " + number(f.max_error) + " rmse " + number(f.rmse) + " psnr " + number(f.psnr) +
                       " dB, " + std::to_string(f.failing_pixels) + " of " + std::to_string(f.pixel_count) +
                       " pixels over tolerance";
    if (!f.image.empty()) text += "\nimage: " + f.image.string();
    if (!f.golden.empty()) text += "\ngolden: " + f.golden.string();
    if (!f.diff.empty()) text += "\ndiff: " + f.diff.string();
    return text;
}

double total_seconds(const std::vector<FrameComparison>& frames) {
    double total = 0;
    for (const auto& f : frames) total += f.seconds;
    return total;
}

}  // namespace

const char* outcome_name(FrameOutcome outcome) {
    switch (outcome) {
    case FrameOutcome::ok: return "ok";
    case FrameOutcome::mismatch: return "mismatch";
    case FrameOutcome::missing_golden: return "missing_golden";
    case FrameOutcome::error: return "error";
    }
    return "error";
}

int CompareReport::count(FrameOutcome outcome) const {
    int n = 0;
    for (const auto& f : frames) n += f.outcome == outcome;
    return n;
}

std::string CompareReport::summary() const {
    std::set<std::string> techniques;
    for (const auto& f : frames) techniques.insert(f.technique);
    return "compare: " + std::to_string(frames.size()) + " frame" + (frames.size() == 1 ? "" : "s") + " of " +
           std::to_string(techniques.size()) + " technique" + (techniques.size() == 1 ? "" : "s") + ": " +
           std::to_string(count(FrameOutcome::ok)) + " ok, " + std::to_string(count(FrameOutcome::mismatch)) +
           " mismatch, " + std::to_string(count(FrameOutcome::missing_golden)) + " missing golden, " +
           std::to_string(count(FrameOutcome::error)) + " error (tolerance " + number(tolerance) + ")";
}

std::string report_json(const CompareReport& report) {
    std::string out = "{\n  \"workspace\": " + json_string(report.workspace) +
                      ",\n  \"tolerance\": " + json_number(report.tolerance) + ",\n  \"summary\": {\"frames\": " +
                      std::to_string(report.frames.size()) +
                      ", \"ok\": " + std::to_string(report.count(FrameOutcome::ok)) +
                      ", \"mismatch\": " + std::to_string(report.count(FrameOutcome::mismatch)) +
                      ", \"missing_golden\": " + std::to_string(report.count(FrameOutcome::missing_golden)) +
                      ", \"error\": " + std::to_string(report.count(FrameOutcome::error)) + "},\n  \"frames\": [";
    for (std::size_t i = 0; i < report.frames.size(); ++i) {
        const FrameComparison& f = report.frames[i];
        out += i ? ",\n    {" : "\n    {";
        out += "\"technique\": " + json_string(f.technique) + ", \"frame\": " + std::to_string(f.frame) +
               ", \"status\": " + json_string(outcome_name(f.outcome)) + ", \"image\": " + json_path(f.image) +
               ", \"golden\": " + json_path(f.golden) + ", \"diff\": " + json_path(f.diff);
        const bool compared = f.outcome == FrameOutcome::ok || f.outcome == FrameOutcome::mismatch;
        if (compared)
            out += ", \"max_error\": " + json_number(f.max_error) + ", \"rmse\": " + json_number(f.rmse) +
                   ", \"psnr\": " + json_number(f.psnr) + ", \"failing_pixels\": " +
                   std::to_string(f.failing_pixels) + ", \"pixels\": " + std::to_string(f.pixel_count);
        out += ", \"seconds\": " + json_number(f.seconds) + ", \"message\": " + json_string(f.message) + "}";
    }
    out += report.frames.empty() ? "]\n}\n" : "\n  ]\n}\n";
    return out;
}

std::string report_junit(const CompareReport& report) {
    const int failures = report.count(FrameOutcome::mismatch) + report.count(FrameOutcome::missing_golden);
    const int errors = report.count(FrameOutcome::error);
    const std::string counts = " tests=\"" + std::to_string(report.frames.size()) + "\" failures=\"" +
                               std::to_string(failures) + "\" errors=\"" + std::to_string(errors) +
                               "\" time=\"" + number(total_seconds(report.frames)) + "\"";
    std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"tamarin replay\"" +
                      counts + ">\n  <testsuite name=\"" + xml_escape(report.workspace) + "\"" + counts + ">\n";
    for (const auto& f : report.frames) {
        out += "    <testcase classname=\"" + xml_escape(report.workspace + "." + f.technique) + "\" name=\"" +
               frame_name(f.frame) + "\" time=\"" + number(f.seconds) + "\">\n";
        switch (f.outcome) {
        case FrameOutcome::ok: break;
        case FrameOutcome::mismatch:
            out += "      <failure type=\"mismatch\" message=\"" + xml_escape(f.message) + "\">" +
                   xml_escape(metrics_text(f)) + "</failure>\n";
            break;
        case FrameOutcome::missing_golden:
            out += "      <failure type=\"missing_golden\" message=\"" + xml_escape(f.message) + "\"/>\n";
            break;
        case FrameOutcome::error:
            out += "      <error type=\"error\" message=\"" + xml_escape(f.message) + "\"/>\n";
            break;
        }
        if (f.outcome == FrameOutcome::ok || f.outcome == FrameOutcome::mismatch)
            out += "      <system-out>" + xml_escape(metrics_text(f)) + "</system-out>\n";
        out += "    </testcase>\n";
    }
    out += "  </testsuite>\n</testsuites>\n";
    return out;
}

Status check_report_name(const fs::path& file) {
    const std::string extension = file.extension().string();
    if (extension == ".json" || extension == ".xml") return ok_status();
    return Diagnostic::error(file.string(), 0, 0,
                             "--report: expected a .json (JSON) or .xml (JUnit XML) file name");
}

Status write_report(const CompareReport& report, const fs::path& file) {
    if (auto name = check_report_name(file); !name) return name;
    return write_file_atomically(file, file.extension() == ".json" ? report_json(report) : report_junit(report));
}

}  // namespace tamarin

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

constexpr FrameOutcome k_outcomes[] = {FrameOutcome::ok, FrameOutcome::mismatch, FrameOutcome::missing_golden,
                                       FrameOutcome::error, FrameOutcome::flake, FrameOutcome::expected_failure,
                                       FrameOutcome::unexpected_pass};

std::string frame_name(int frame) {
    char name[24];
    std::snprintf(name, sizeof name, "frame_%04d", frame);
    return name;
}

std::string metrics_text(const FrameComparison& f) {
    std::string text = "max " + number(f.max_error) + " rmse " + number(f.rmse) + " psnr " + number(f.psnr) +
                       " dB, " + std::to_string(f.failing_pixels) + " of " + std::to_string(f.pixel_count) +
                       " pixels over tolerance";
    if (f.has_flip) {
        text += "\nflip mean " + number(f.flip_mean);
        for (const auto& [percentile, value] : f.flip_percentiles) text += ", p" + number(percentile) + " " + number(value);
        if (!f.heatmap.empty()) text += "\nflip heat map: " + f.heatmap.string();
    }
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
    case FrameOutcome::flake: return "flake";
    case FrameOutcome::expected_failure: return "expected_failure";
    case FrameOutcome::unexpected_pass: return "unexpected_pass";
    }
    return "error";
}

int CompareReport::count(FrameOutcome outcome) const {
    int n = 0;
    for (const auto& f : frames) n += f.outcome == outcome;
    return n;
}

std::string CompareReport::summary() const {
    std::set<std::string> techniques;  // a technique of each workspace of a suite counts once
    for (const auto& f : frames) techniques.insert(f.workspace + "/" + f.technique);
    return "compare: " + std::to_string(frames.size()) + " frame" + (frames.size() == 1 ? "" : "s") + " of " +
           std::to_string(techniques.size()) + " technique" + (techniques.size() == 1 ? "" : "s") + ": " +
           std::to_string(count(FrameOutcome::ok)) + " ok, " + std::to_string(count(FrameOutcome::mismatch)) +
           " mismatch, " + std::to_string(count(FrameOutcome::missing_golden)) + " missing golden, " +
           std::to_string(count(FrameOutcome::error)) + " error (tolerance " + number(tolerance) + ")" +
           expectation_summary();
}

// Only runs that reran or had expectations say more, so a plain compare's line stays as it was.
std::string CompareReport::expectation_summary() const {
    const int flakes = count(FrameOutcome::flake), expected = count(FrameOutcome::expected_failure),
              unexpected = count(FrameOutcome::unexpected_pass);
    if (flakes + expected + unexpected == 0) return "";
    return "; " + std::to_string(flakes) + " flake, " + std::to_string(expected) + " expected failure, " +
           std::to_string(unexpected) + " unexpected pass";
}

int CompareReport::verdict_exit_code() const {
    if (count(FrameOutcome::error) > 0) return 2;
    return count(FrameOutcome::mismatch) + count(FrameOutcome::missing_golden) +
                       count(FrameOutcome::unexpected_pass) > 0
               ? 1
               : 0;
}

std::string report_json(const CompareReport& report) {
    std::string out = "{\n  \"workspace\": " + json_string(report.workspace) +
                      ",\n  \"tolerance\": " + json_number(report.tolerance) + ",\n  \"summary\": {\"frames\": " +
                      std::to_string(report.frames.size());
    for (const FrameOutcome o : k_outcomes) out += ", " + json_string(outcome_name(o)) + ": " + std::to_string(report.count(o));
    out += "},\n  \"summary_line\": " + json_string(report.summary());
    if (report.exit_code >= 0) out += ",\n  \"exit_code\": " + std::to_string(report.exit_code);
    const CompareMetric& m = report.metric;
    out += ",\n  \"metric\": {\"name\": " + json_string(m.flip ? "flip" : "tolerance");
    if (m.flip)
        out += ", \"flip_mean_threshold\": " + json_number(m.flip_mean_threshold) +
               ", \"max_abs_guard\": " + json_number(m.max_abs_guard) +
               ", \"pixels_per_degree\": " + json_number(m.pixels_per_degree);
    out += "}";
    if (!report.device.key.empty())
        out += ",\n  \"device\": {\"key\": " + json_string(report.device.key) + ", \"vendor\": " +
               json_string(report.device.vendor) + ", \"renderer\": " + json_string(report.device.renderer) +
               ", \"version\": " + json_string(report.device.version) + "}";
    if (report.shard_count > 0)
        out += ",\n  \"shard\": {\"index\": " + std::to_string(report.shard_index) +
               ", \"count\": " + std::to_string(report.shard_count) + "}";
    if (report.suite_items >= 0)
        out += ",\n  \"suite\": {\"items\": " + std::to_string(report.suite_items) +
               ", \"fingerprint\": " + json_string(report.suite_fingerprint) + "}";
    out += ",\n  \"frames\": [";
    for (std::size_t i = 0; i < report.frames.size(); ++i) {
        const FrameComparison& f = report.frames[i];
        out += i ? ",\n    {" : "\n    {";
        if (!f.workspace.empty()) out += "\"workspace\": " + json_string(f.workspace) + ", ";
        if (f.item >= 0) out += "\"item\": " + std::to_string(f.item) + ", ";
        out += "\"technique\": " + json_string(f.technique) + ", \"frame\": " + std::to_string(f.frame) +
               ", \"status\": " + json_string(outcome_name(f.outcome)) + ", \"image\": " + json_path(f.image) +
               ", \"golden\": " + json_path(f.golden) + ", \"diff\": " + json_path(f.diff);
        if (!f.device.empty()) out += ", \"device\": " + json_string(f.device);
        if (f.pixel_count > 0)
            out += ", \"max_error\": " + json_number(f.max_error) + ", \"rmse\": " + json_number(f.rmse) +
                   ", \"psnr\": " + json_number(f.psnr) + ", \"failing_pixels\": " +
                   std::to_string(f.failing_pixels) + ", \"pixels\": " + std::to_string(f.pixel_count);
        if (f.has_flip) {
            out += ", \"flip\": {\"mean\": " + json_number(f.flip_mean) + ", \"percentiles\": {";
            for (std::size_t p = 0; p < f.flip_percentiles.size(); ++p)
                out += (p ? ", " : "") + json_string(number(f.flip_percentiles[p].first)) + ": " +
                       json_number(f.flip_percentiles[p].second);
            out += "}, \"heatmap\": " + json_path(f.heatmap) + "}";
        }
        if (!f.expectation.empty()) out += ", \"expectation\": " + json_string(f.expectation);
        out += ", \"seconds\": " + json_number(f.seconds) + ", \"message\": " + json_string(f.message) + "}";
    }
    out += report.frames.empty() ? "]\n}\n" : "\n  ]\n}\n";
    return out;
}

std::string report_junit(const CompareReport& report) {
    const int failures = report.count(FrameOutcome::mismatch) + report.count(FrameOutcome::missing_golden) +
                         report.count(FrameOutcome::unexpected_pass);
    const int errors = report.count(FrameOutcome::error);
    const std::string counts = " tests=\"" + std::to_string(report.frames.size()) + "\" failures=\"" +
                               std::to_string(failures) + "\" errors=\"" + std::to_string(errors) +
                               "\" skipped=\"" + std::to_string(report.count(FrameOutcome::expected_failure)) +
                               "\" time=\"" + number(total_seconds(report.frames)) + "\"";
    std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"tamarin replay\"" +
                      counts + ">\n  <testsuite name=\"" + xml_escape(report.workspace) + "\"" + counts + ">\n";
    for (const auto& f : report.frames) {
        const std::string& workspace = f.workspace.empty() ? report.workspace : f.workspace;
        out += "    <testcase classname=\"" + xml_escape(workspace + "." + f.technique) + "\" name=\"" +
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
        case FrameOutcome::flake: break;  // passed; its system-out says it is a flake
        case FrameOutcome::expected_failure:
            out += "      <skipped message=\"" + xml_escape("expected failure: " + f.expectation) + "\"/>\n";
            break;
        case FrameOutcome::unexpected_pass:
            out += "      <failure type=\"unexpected_pass\" message=\"" + xml_escape(f.message) + "\"/>\n";
            break;
        }
        if (f.outcome == FrameOutcome::flake)
            out += "      <system-out>" + xml_escape("flake: " + f.message) + "</system-out>\n";
        else if (f.pixel_count > 0)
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

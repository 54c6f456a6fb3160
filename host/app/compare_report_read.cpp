// read_report_json: a report written by report_json, read back for `report merge` (the shards'
// reports) and --shard-timings. Only what report_json writes is read; anything else is an error
// naming the file and the frame.
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/compare_report.h"

namespace tamarin {

namespace fs = std::filesystem;

namespace {

using nlohmann::json;

bool outcome_from_name(const std::string& name, FrameOutcome& outcome) {
    for (const FrameOutcome o : {FrameOutcome::ok, FrameOutcome::mismatch, FrameOutcome::missing_golden,
                                 FrameOutcome::error, FrameOutcome::flake, FrameOutcome::expected_failure,
                                 FrameOutcome::unexpected_pass}) {
        if (name == outcome_name(o)) {
            outcome = o;
            return true;
        }
    }
    return false;
}

template <class T>
T get_or(const json& object, const char* key, T fallback) {
    const auto it = object.find(key);
    if (it == object.end() || it->is_null()) return fallback;
    try {
        return it->get<T>();
    } catch (const json::exception&) {
        return fallback;
    }
}

fs::path path_or_empty(const json& object, const char* key) { return get_or<std::string>(object, key, ""); }

// JSON has no infinity: an exact match's PSNR was written as null.
double psnr_of(const json& object) {
    const auto it = object.find("psnr");
    if (it == object.end() || !it->is_number()) return std::numeric_limits<double>::infinity();
    return it->get<double>();
}

}  // namespace

Expected<CompareReport> read_report_json(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return Diagnostic::error(file.string(), 0, 0, "cannot read the report");
    std::ostringstream text;
    text << in.rdbuf();
    const json document = json::parse(text.str(), nullptr, false);
    if (document.is_discarded() || !document.is_object() || !document.contains("frames") ||
        !document["frames"].is_array())
        return Diagnostic::error(file.string(), 0, 0,
                                 "not a replay report: expected the JSON that replay --report FILE.json writes");
    CompareReport report;
    report.workspace = get_or<std::string>(document, "workspace", "");
    report.tolerance = get_or<double>(document, "tolerance", 0.0);
    report.exit_code = get_or<int>(document, "exit_code", -1);
    if (const auto m = document.find("metric"); m != document.end() && m->is_object()) {
        report.metric.flip = get_or<std::string>(*m, "name", "") == "flip";
        report.metric.flip_mean_threshold = get_or<double>(*m, "flip_mean_threshold", 0.0);
        report.metric.max_abs_guard = get_or<double>(*m, "max_abs_guard", 0.0);
        report.metric.pixels_per_degree = get_or<double>(*m, "pixels_per_degree", 0.0);
    }
    if (const auto d = document.find("device"); d != document.end() && d->is_object())
        report.device = {get_or<std::string>(*d, "key", ""), get_or<std::string>(*d, "vendor", ""),
                         get_or<std::string>(*d, "renderer", ""), get_or<std::string>(*d, "version", "")};
    if (const auto s = document.find("shard"); s != document.end() && s->is_object()) {
        report.shard_index = get_or<int>(*s, "index", 0);
        report.shard_count = get_or<int>(*s, "count", 0);
    }
    if (const auto s = document.find("suite"); s != document.end() && s->is_object()) {
        report.suite_items = get_or<long>(*s, "items", -1);
        report.suite_fingerprint = get_or<std::string>(*s, "fingerprint", "");
    }
    std::size_t index = 0;
    for (const json& f : document["frames"]) {
        FrameComparison frame;
        const std::string status = f.is_object() ? get_or<std::string>(f, "status", "") : "";
        if (!f.is_object() || !f.contains("technique") || !f["technique"].is_string() || !f.contains("frame") ||
            !f["frame"].is_number_integer() || !outcome_from_name(status, frame.outcome))
            return Diagnostic::error(file.string(), 0, 0,
                                     "frames[" + std::to_string(index) +
                                         "]: expected an object with a technique, a frame and a known status");
        frame.workspace = get_or<std::string>(f, "workspace", "");
        frame.item = get_or<long>(f, "item", -1);
        frame.device = get_or<std::string>(f, "device", "");
        frame.technique = f["technique"].get<std::string>();
        frame.frame = f["frame"].get<int>();
        frame.image = path_or_empty(f, "image");
        frame.golden = path_or_empty(f, "golden");
        frame.diff = path_or_empty(f, "diff");
        frame.max_error = get_or<double>(f, "max_error", 0.0);
        frame.rmse = get_or<double>(f, "rmse", 0.0);
        frame.psnr = psnr_of(f);
        frame.failing_pixels = get_or<std::uint64_t>(f, "failing_pixels", 0);
        frame.pixel_count = get_or<std::uint64_t>(f, "pixels", 0);
        if (const auto flip = f.find("flip"); flip != f.end() && flip->is_object()) {
            frame.has_flip = true;
            frame.flip_mean = get_or<double>(*flip, "mean", 0.0);
            if (const auto p = flip->find("percentiles"); p != flip->end() && p->is_object())
                for (const auto& [key, value] : p->items())
                    if (value.is_number())
                        frame.flip_percentiles.emplace_back(std::strtod(key.c_str(), nullptr), value.get<double>());
            std::sort(frame.flip_percentiles.begin(), frame.flip_percentiles.end());
            frame.heatmap = path_or_empty(*flip, "heatmap");
        }
        frame.expectation = get_or<std::string>(f, "expectation", "");
        frame.seconds = get_or<double>(f, "seconds", 0.0);
        frame.message = get_or<std::string>(f, "message", "");
        report.frames.push_back(std::move(frame));
        ++index;
    }
    return report;
}

}  // namespace tamarin

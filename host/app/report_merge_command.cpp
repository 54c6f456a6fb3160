// tamarin report merge SHARD.json… [--json ALL.json] [--junit ALL.xml]: the reports of the
// shards of one suite (replay --shard K/N --report …) as the one report, summary line and exit
// code a single process replaying the whole suite gives. A shard that never reported, one that
// reported twice, or reports of different suites are errors that name the shard and the files.
#include <algorithm>
#include <cstdio>
#include <map>

#include "app/commands.h"
#include "app/compare_report.h"
#include "app/scale_options.h"

namespace tamarin {

namespace fs = std::filesystem;

namespace {

std::string file_list(const std::map<int, fs::path>& by_shard) {
    std::string list;
    for (const auto& [index, file] : by_shard) list += (list.empty() ? "" : ", ") + file.string();
    return list;
}

// The merged report, or the error that stops the merge.
Expected<CompareReport> merge_reports(const std::vector<fs::path>& files) {
    if (files.empty()) return Diagnostic::error("report merge: expected the shards' JSON reports");
    CompareReport merged;
    std::map<int, fs::path> by_shard;
    int worst_exit = 0;
    for (std::size_t i = 0; i < files.size(); ++i) {
        auto shard = read_report_json(files[i]);
        if (!shard) return shard.error();
        if (shard->shard_count <= 0)
            return Diagnostic::error(files[i].string(), 0, 0,
                                     "not a shard's report (it has no \"shard\"): replay it with --shard K/N or --shard auto");
        if (i == 0) {
            merged = *shard;
            merged.frames.clear();
        } else if (shard->shard_count != merged.shard_count || shard->suite_fingerprint != merged.suite_fingerprint) {
            return Diagnostic::error(files[i].string(), 0, 0,
                                     "shard " + std::to_string(shard->shard_index) + " of " +
                                         std::to_string(shard->shard_count) + " of suite " + shard->suite_fingerprint +
                                         " does not belong with " + files[0].string() + " (" +
                                         std::to_string(merged.shard_count) + " shards of suite " +
                                         merged.suite_fingerprint + ")");
        }
        if (const auto [it, fresh] = by_shard.emplace(shard->shard_index, files[i]); !fresh)
            return Diagnostic::error(files[i].string(), 0, 0,
                                     "shard " + std::to_string(shard->shard_index) + " of " +
                                         std::to_string(shard->shard_count) + " was already reported by " +
                                         it->second.string());
        worst_exit = std::max(worst_exit, shard->exit_code);
        for (auto& frame : shard->frames) merged.frames.push_back(std::move(frame));
        if (merged.device.key.empty()) merged.device = shard->device;
    }
    std::vector<int> missing;
    for (int k = 0; k < merged.shard_count; ++k)
        if (!by_shard.count(k)) missing.push_back(k);
    if (!missing.empty()) {
        std::string names;
        for (const int k : missing) names += (names.empty() ? "" : ", ") + std::to_string(k);
        return Diagnostic::error("report merge: shard" + std::string(missing.size() == 1 ? " " : "s ") + names + " of " +
                                 std::to_string(merged.shard_count) + " never reported (reports given: " +
                                 file_list(by_shard) + ")");
    }
    merged.shard_index = merged.shard_count = 0;  // the merged report is the whole suite's
    std::stable_sort(merged.frames.begin(), merged.frames.end(),
                     [](const FrameComparison& a, const FrameComparison& b) { return a.item < b.item; });
    for (std::size_t i = 1; i < merged.frames.size(); ++i)
        if (merged.frames[i].item == merged.frames[i - 1].item)
            return Diagnostic::error("report merge: work item " + std::to_string(merged.frames[i].item) + " (" +
                                     merged.frames[i].technique + " frame " + std::to_string(merged.frames[i].frame) +
                                     ") was reported by more than one shard");
    if (merged.suite_items >= 0 && static_cast<long>(merged.frames.size()) != merged.suite_items)
        return Diagnostic::error("report merge: the shards reported " + std::to_string(merged.frames.size()) + " of the " +
                                 std::to_string(merged.suite_items) + " work items of the suite (" +
                                 file_list(by_shard) + ")");
    merged.exit_code = std::max(worst_exit, merged.verdict_exit_code());
    return merged;
}

}  // namespace

int report_merge_command(const ReportMergeOptions& options) {
    for (const auto* out : {&options.json, &options.junit}) {
        if (!*out) continue;
        const bool json = out == &options.json;
        if ((*out)->extension() != (json ? ".json" : ".xml")) {
            print_diagnostic(Diagnostic::error((*out)->string(), 0, 0,
                                               json ? "--json: expected a .json file name" : "--junit: expected a .xml file name"));
            return k_exit_error;
        }
    }
    auto merged = merge_reports(options.shards);
    if (!merged) {
        print_diagnostic(merged.error());
        return k_exit_error;
    }
    std::printf("%s\n", merged->summary().c_str());
    int exit_code = merged->exit_code;
    for (const auto* out : {&options.json, &options.junit}) {
        if (!*out) continue;
        if (auto written = write_report(*merged, **out); written) {
            std::printf("%s\n", (*out)->string().c_str());
        } else {
            print_diagnostic(written.error());
            exit_code = k_exit_error;
        }
    }
    return exit_code;
}

}  // namespace tamarin

// The command rows (main.cpp): `report` holds `merge`; `devices` takes no flags.
namespace tamarin {
namespace {
ReportMergeOptions g_merge;
}  // namespace

void add_report_options(CLI::App& command) {
    command.require_subcommand(1);
    add_report_merge_command(command, g_merge);
}

int run_report(const StageReporter&) { return report_merge_command(g_merge); }

void add_devices_options(CLI::App&) {}

int run_devices(const StageReporter&) { return devices_command(); }

}  // namespace tamarin

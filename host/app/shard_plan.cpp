#include "app/shard_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "app/compare_report.h"

namespace tamarin {

namespace {

// A non-negative integer, all of `text`; false for anything else.
bool parse_count(const std::string& text, long& value) {
    if (text.empty() || text.size() > 9) return false;
    for (const char c : text)
        if (c < '0' || c > '9') return false;
    value = std::strtol(text.c_str(), nullptr, 10);
    return true;
}

Expected<ShardSpec> make_shard(long index, long count, std::string source) {
    if (count < 1 || count > 100000 || index < 0 || index >= count)
        return Diagnostic::error(source + ": not a shard: expected K/N with 0 <= K < N <= 100000");
    return ShardSpec{static_cast<int>(index), static_cast<int>(count), std::move(source)};
}

}  // namespace

Expected<ShardSpec> parse_shard(const std::string& text) {
    const auto slash = text.find('/');
    long index = 0, count = 0;
    if (slash == std::string::npos || !parse_count(text.substr(0, slash), index) ||
        !parse_count(text.substr(slash + 1), count))
        return Diagnostic::error("--shard: expected K/N (shard K of N, counted from 0) or 'auto', got '" + text + "'");
    return make_shard(index, count, "--shard " + text);
}

Expected<ShardSpec> shard_from_environment(const EnvironmentLookup& environment) {
    auto get = [&](const char* name) -> std::string {
        const char* value = environment(name);
        return value ? value : "";
    };
    auto number = [&](const char* name, long& value) -> Status {
        if (parse_count(get(name), value)) return ok_status();
        return Diagnostic::error("--shard auto: " + std::string(name) + "='" + get(name) +
                                 "' is not a non-negative integer");
    };
    long index = 0, count = 0;
    if (!get("SLURM_ARRAY_TASK_ID").empty()) {
        if (auto s = number("SLURM_ARRAY_TASK_ID", index); !s) return s.error();
        const std::string id = "SLURM_ARRAY_TASK_ID=" + get("SLURM_ARRAY_TASK_ID");
        // An array 0-(N-1) has MIN 0 and COUNT N; --array=1-8 has MIN 1, so MIN and MAX say more.
        if (!get("SLURM_ARRAY_TASK_MIN").empty() && !get("SLURM_ARRAY_TASK_MAX").empty()) {
            long min = 0, max = 0;
            if (auto s = number("SLURM_ARRAY_TASK_MIN", min); !s) return s.error();
            if (auto s = number("SLURM_ARRAY_TASK_MAX", max); !s) return s.error();
            return make_shard(index - min, max - min + 1,
                              id + " of SLURM_ARRAY_TASK_MIN..MAX=" + std::to_string(min) + ".." + std::to_string(max));
        }
        if (auto s = number("SLURM_ARRAY_TASK_COUNT", count); !s) return s.error();
        return make_shard(index, count, id + " of SLURM_ARRAY_TASK_COUNT=" + std::to_string(count));
    }
    if (!get("CI_NODE_INDEX").empty()) {
        if (auto s = number("CI_NODE_INDEX", index); !s) return s.error();
        if (auto s = number("CI_NODE_TOTAL", count); !s) return s.error();
        // GitLab counts its parallel jobs from 1.
        return make_shard(index - 1, count,
                          "CI_NODE_INDEX=" + std::to_string(index) + " of CI_NODE_TOTAL=" + std::to_string(count));
    }
    if (!get("TAMARIN_SHARD_INDEX").empty()) {
        if (auto s = number("TAMARIN_SHARD_INDEX", index); !s) return s.error();
        if (auto s = number("TAMARIN_SHARD_COUNT", count); !s) return s.error();
        return make_shard(index, count,
                          "TAMARIN_SHARD_INDEX=" + std::to_string(index) + " of TAMARIN_SHARD_COUNT=" +
                              std::to_string(count));
    }
    return Diagnostic::error(
        "--shard auto: no shard index in the environment: expected SLURM_ARRAY_TASK_ID (a Slurm job array), "
        "CI_NODE_INDEX and CI_NODE_TOTAL (GitLab parallel:), or TAMARIN_SHARD_INDEX and TAMARIN_SHARD_COUNT "
        "(e.g. a GitHub Actions matrix: strategy.job-index and strategy.job-total)");
}

std::string work_item_key(const std::string& workspace, const std::string& technique, int frame) {
    char name[24];
    std::snprintf(name, sizeof name, "frame_%04d", frame);
    return workspace + "/" + technique + "/" + name;
}

Expected<std::map<std::string, double>> load_timings(const std::filesystem::path& report) {
    auto earlier = read_report_json(report);
    if (!earlier) {
        Diagnostic d = earlier.error();
        d.message = "--shard-timings: " + d.message;
        return d;
    }
    std::map<std::string, double> seconds;
    for (const auto& f : earlier->frames)
        seconds[work_item_key(f.workspace.empty() ? earlier->workspace : f.workspace, f.technique, f.frame)] =
            f.seconds;
    return seconds;
}

std::vector<int> partition_work(const std::vector<double>& costs, int count) {
    const std::size_t n = costs.size();
    std::vector<int> shard_of(n, 0);
    if (count <= 1 || n == 0) return shard_of;
    double total = 0;
    for (const double c : costs) total += std::max(0.0, c);
    std::vector<double> prefix(n + 1, 0.0);  // prefix[i]: cost of the first i items
    for (std::size_t i = 0; i < n; ++i)
        prefix[i + 1] = prefix[i] + (total > 0 ? std::max(0.0, costs[i]) : 1.0);
    if (!(total > 0)) total = static_cast<double>(n);
    std::size_t begin = 0;
    for (int k = 0; k < count; ++k) {
        std::size_t end = n;
        if (k + 1 < count) {
            // The cut nearest to the target; ties go to the earlier cut, so equal costs round
            // the same way for every k.
            const double target = total * (k + 1) / count;
            end = begin;
            while (end < n && std::abs(prefix[end + 1] - target) < std::abs(prefix[end] - target)) ++end;
        }
        for (std::size_t i = begin; i < end; ++i) shard_of[i] = k;
        begin = end;
    }
    return shard_of;
}

}  // namespace tamarin

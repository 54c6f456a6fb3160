#include "app/perceptual_compare.h"

#include <cstdio>

#include "live/session.h"

namespace tamarin {

bool flip_compare(const Image& actual, const Image& golden, double max_abs_difference,
                  const FlipThresholds& thresholds, FrameComparison& result) {
    auto map = flip_error(golden, actual, thresholds.pixels_per_degree);
    if (!map) {
        result.message = format_diagnostic(map.error());
        return false;
    }
    result.has_flip = true;
    result.flip_mean = map->mean();
    result.flip_percentiles.clear();
    std::string percentiles;
    for (const double p : thresholds.percentiles) {
        result.flip_percentiles.emplace_back(p, map->percentile(p));
        char text[48];
        std::snprintf(text, sizeof text, ", p%g %.4f", p, result.flip_percentiles.back().second);
        percentiles += text;
    }
    const FlipVerdict verdict = judge_flip(result.flip_mean, max_abs_difference, thresholds);
    std::printf("%s: flip mean %.4f%s (threshold %.4f, guard max abs %.4f): %s\n", result.image.string().c_str(),
                result.flip_mean, percentiles.c_str(), thresholds.mean, thresholds.max_abs,
                verdict.pass ? "ok" : "MISMATCH");
    if (verdict.pass) return true;
    result.message = verdict.reason;
    std::filesystem::path heatmap = result.image;
    heatmap.replace_extension(".flip.png");
    if (auto saved = save_image(flip_heatmap(*map), heatmap); saved) {
        result.heatmap = heatmap;
        std::printf("%s: FLIP heat map\n", heatmap.string().c_str());
    } else {
        print_diagnostic(saved.error());
    }
    return false;
}

}  // namespace tamarin

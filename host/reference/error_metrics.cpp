#include "reference/error_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "reference/gl_sampling.h"

namespace tamarin {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

bool finite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

class Accumulator {
public:
    void add(const glm::dvec3& rendered, const glm::dvec3& expected) {
        ++m_stats.pixels;
        if (!finite(rendered) || !finite(expected)) {
            ++m_stats.nan_or_inf;
            return;
        }
        const glm::dvec3 diff = glm::abs(rendered - expected);
        m_stats.max_abs = std::max({m_stats.max_abs, diff.x, diff.y, diff.z});
        m_sum_squares += glm::dot(diff, diff);
    }

    ErrorStats finish() const {
        ErrorStats s = m_stats;
        const std::uint64_t finite_pixels = s.pixels - s.nan_or_inf;
        const double mse = finite_pixels > 0
                               ? m_sum_squares / (3.0 * static_cast<double>(finite_pixels))
                               : 0.0;
        s.rmse = std::sqrt(mse);
        s.psnr = mse > 0.0 ? -10.0 * std::log10(mse) : infinity;  // 10·log10(1² / mse)
        return s;
    }

private:
    ErrorStats m_stats;
    double m_sum_squares = 0.0;
};

ErrorStats invalid_stats() {
    ErrorStats s;
    s.max_abs = s.rmse = infinity;
    s.psnr = -infinity;
    return s;
}

}  // namespace

std::vector<PixelClass> classify_coverage(const std::vector<std::uint8_t>& coverage, int width,
                                          int height) {
    const std::size_t count =
        width > 0 && height > 0 ? static_cast<std::size_t>(width) * height : 0;
    auto covered = [&](int x, int y) {
        const std::size_t i = static_cast<std::size_t>(y) * width + x;
        return i < coverage.size() && coverage[i] != 0;
    };
    std::vector<PixelClass> classes(count, PixelClass::background);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const bool self = covered(x, y);
            bool differs = false;
            for (int dy = -1; dy <= 1 && !differs; ++dy)
                for (int dx = -1; dx <= 1 && !differs; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx >= 0 && ny >= 0 && nx < width && ny < height && covered(nx, ny) != self)
                        differs = true;
                }
            classes[static_cast<std::size_t>(y) * width + x] =
                differs ? PixelClass::silhouette
                        : (self ? PixelClass::interior : PixelClass::background);
        }
    }
    return classes;
}

FrameError compare_with_reference(const Image& rendered, const std::vector<glm::dvec3>& reference,
                                  const std::vector<std::uint8_t>& coverage,
                                  glm::dvec3 clear_color_linear) {
    const std::size_t count = rendered.empty() || rendered.width < 0 || rendered.height < 0
                                  ? 0
                                  : static_cast<std::size_t>(rendered.width) * rendered.height;
    if (count == 0 || rendered.channels < 1 || reference.size() != count ||
        coverage.size() != count || rendered.pixels.size() < rendered.byte_size()) {
        return {invalid_stats(), invalid_stats(), invalid_stats()};
    }
    const std::vector<PixelClass> classes =
        classify_coverage(coverage, rendered.width, rendered.height);
    Accumulator interior, silhouette, all;
    for (int y = 0; y < rendered.height; ++y) {
        for (int x = 0; x < rendered.width; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * rendered.width + x;
            const glm::dvec3 got(linear_texel(rendered, x, y));
            const glm::dvec3 expected = coverage[i] != 0 ? reference[i] : clear_color_linear;
            all.add(got, expected);
            if (classes[i] == PixelClass::interior) interior.add(got, expected);
            else if (classes[i] == PixelClass::silhouette) silhouette.add(got, expected);
        }
    }
    return {interior.finish(), silhouette.finish(), all.finish()};
}

}  // namespace tamarin

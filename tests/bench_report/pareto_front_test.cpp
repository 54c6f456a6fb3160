// The Pareto front is drawn per family of techniques: a point is beaten only by points of its
// own family, so the cheapest way to do plain texturing does not hide every environment map.
#include <gtest/gtest.h>

#include "bench/bench_report.h"

namespace tamarin {
namespace {

BenchPoint point(const std::string& technique, const std::string& family, double ms, double rmse) {
    BenchPoint p;
    p.technique = technique;
    p.family = family;
    p.best_ms = ms;
    p.scored = true;
    p.error.interior.rmse = rmse;
    return p;
}

TEST(ParetoFront, APointIsBeatenOnlyWithinItsFamily) {
    const std::vector<BenchPoint> points = {
        point("basic_texture", "texturing", 0.1, 0.001),           // 0: beats everything below globally
        point("cube_map", "environment mapping", 0.5, 0.01),       // 1: on the environment front
        point("sphere_map", "environment mapping", 0.4, 0.05),     // 2: faster, worse: on it too
        point("equirect_map", "environment mapping", 0.6, 0.02),   // 3: beaten by cube_map
        point("multitexture", "texturing", 0.2, 0.002),            // 4: beaten by basic_texture
    };
    EXPECT_EQ(pareto_front(points), (std::vector<std::size_t>{2, 1, 0}));  // by family, then time
}

TEST(ParetoFront, UnscoredPointsAreNeitherOnItNorBeatAnything) {
    std::vector<BenchPoint> points = {point("a", "f", 0.1, 0.0), point("b", "f", 0.5, 0.01)};
    points[0].scored = false;
    EXPECT_EQ(pareto_front(points), (std::vector<std::size_t>{1}));
}

}  // namespace
}  // namespace tamarin

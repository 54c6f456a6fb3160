// Uniformly distributed unit vectors in double, reproducible from a seed: the sample sets of
// the tests that sweep all directions (environment lookups, cube-map faces).
#pragma once

#include <random>
#include <vector>

#include <glm/glm.hpp>

namespace tamarin::testing {

inline std::vector<glm::dvec3> random_directions(int count, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> normal;
    std::vector<glm::dvec3> out;
    while (static_cast<int>(out.size()) < count) {
        const glm::dvec3 v(normal(rng), normal(rng), normal(rng));
        if (glm::length(v) > 1e-3) out.push_back(glm::normalize(v));
    }
    return out;
}

}  // namespace tamarin::testing

// Normalising a direction that may be huge, tiny, zero or not finite (a user's camera, a
// texel direction at a cube's edge) without overflow, underflow or NaN.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace tamarin {

// Unit length for any finite non-zero vector, however large or small (scaling by the largest
// component first keeps the squared length from overflowing or underflowing); +Y otherwise.
inline glm::dvec3 safe_normalize(const glm::dvec3& v) {
    const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    if (!(m > 0.0) || !std::isfinite(m)) return {0.0, 1.0, 0.0};
    const glm::dvec3 scaled = v / m;
    return scaled / std::sqrt(glm::dot(scaled, scaled));
}

}  // namespace tamarin

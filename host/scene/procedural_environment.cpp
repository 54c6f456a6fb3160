#include "scene/procedural_environment.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/safe_normalize.h"

namespace tamarin {
namespace {

using glm::dvec3;

double smoothstep(double edge0, double edge1, double x) {
    const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

// Angle between unit vectors; atan2 stays accurate for tiny angles, where acos does not.
double angle_between(const dvec3& a, const dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

constexpr dvec3 zenith_blue{0.08, 0.20, 0.60};
constexpr dvec3 haze_warm{1.00, 0.85, 0.70};  // towards +X
constexpr dvec3 haze_cool{0.70, 0.90, 0.95};  // towards −X
constexpr dvec3 ground_light{0.40, 0.33, 0.25};
constexpr dvec3 ground_dark{0.20, 0.165, 0.125};
constexpr dvec3 sun_colour{1.00, 0.93, 0.82};

// Horizon haze colour; d.x is cos(azimuth from +X) · cos(elevation), so the tint is a smooth
// function of the direction (and vanishes towards the zenith, where azimuth is undefined).
dvec3 haze(const dvec3& d) { return glm::mix(haze_cool, haze_warm, 0.5 + 0.5 * d.x); }

// ±1 by the parity of the unit cell containing x, scaled down to 0 within `width` of a cell
// edge: a continuous square wave whose edges are ramps instead of steps.
double soft_square_wave(double x, double width) {
    const double sign = std::fmod(std::floor(x), 2.0) == 0.0 ? 1.0 : -1.0;
    const double to_edge = std::abs(x - std::round(x));
    return sign * std::min(1.0, to_edge / width);
}

dvec3 ground(const dvec3& d) {
    const double down = -d.y;
    dvec3 colour = 0.5 * (ground_light + ground_dark);
    // Beyond 10 units (within ~5.7° of the horizon) the checker has long faded out; this also
    // keeps the division below away from y = 0.
    if (down > 0.1) {
        const double distance = 1.0 / down;  // |p| for the unit direction d
        const double contrast = 1.0 - smoothstep(2.5, 6.0, distance);
        if (contrast > 0.0) {
            const double px = d.x / down, pz = d.z / down;
            // Cells foreshorten by ~distance² towards the horizon; widen the edge ramps to match.
            const double width = 0.02 + 0.01 * distance * distance;
            const double checker = soft_square_wave(px, width) * soft_square_wave(pz, width);
            colour = glm::mix(ground_dark, ground_light, 0.5 + 0.5 * contrast * checker);
        }
    }
    // A little aerial haze near the horizon.
    return glm::mix(colour, haze(d), 0.35 * (1.0 - smoothstep(0.0, 0.25, std::max(down, 0.0))));
}

// Coloured beacons on the horizon at the four cardinal azimuths.
dvec3 add_beacons(const dvec3& d, dvec3 sky) {
    const double height = 1.0 - smoothstep(0.17, 0.23, d.y);  // fades out by ~13° elevation
    if (height <= 0.0) return sky;
    struct Beacon {
        double ax, az;
        dvec3 colour;
    };
    static constexpr Beacon beacons[] = {
        {1.0, 0.0, {0.85, 0.10, 0.08}},    // +X red
        {0.0, 1.0, {0.10, 0.65, 0.12}},    // +Z green
        {-1.0, 0.0, {0.75, 0.10, 0.75}},   // −X magenta
        {0.0, -1.0, {0.90, 0.75, 0.10}},   // −Z yellow
    };
    for (const Beacon& b : beacons) {
        // Azimuthal angle between d's horizontal part and the beacon's axis.
        const double along = d.x * b.ax + d.z * b.az;
        const double across = std::abs(d.x * b.az - d.z * b.ax);
        const double azimuth = std::atan2(across, along);
        const double weight = height * (1.0 - smoothstep(0.08, 0.13, azimuth));
        sky = glm::mix(sky, b.colour, 0.85 * weight);
    }
    return sky;
}

}  // namespace

dvec3 ProceduralEnvironment::radiance(dvec3 direction) const {
    const dvec3 d = safe_normalize(direction);

    const double up = std::max(d.y, 0.0);
    const double to_zenith = 1.0 - (1.0 - up) * (1.0 - up);
    dvec3 sky = add_beacons(d, glm::mix(haze(d), zenith_blue, to_zenith));

    const double radius = sun_angular_radius;
    const double strength = std::isfinite(sun_radiance) ? std::max(sun_radiance, 0.0) : 0.0;
    if (radius > 0.0 && std::isfinite(radius) && strength > 0.0) {
        const double a = angle_between(d, safe_normalize(sun_direction));
        const double disc = 1.0 - smoothstep(0.9 * radius, 1.1 * radius, a);
        const double glow = 0.03 * std::exp(-(a * a) / (9.0 * radius * radius)) +
                            0.008 * std::exp(-a / 0.35);
        sky += sun_colour * (strength * (disc + glow));
    }

    // A narrow but continuous horizon.
    return glm::mix(ground(d), sky, smoothstep(-0.01, 0.01, d.y));
}

dvec3 ProceduralEnvironment::radiance_average(dvec3 center_dir, double cone_half_angle,
                                              int samples) const {
    const dvec3 c = safe_normalize(center_dir);
    if (samples <= 1 || !(cone_half_angle > 0.0)) return radiance(c);
    const double alpha = std::min(cone_half_angle, std::numbers::pi);

    // An orthonormal frame around c.
    const dvec3 helper = std::abs(c.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0);
    const dvec3 t = glm::normalize(glm::cross(helper, c));
    const dvec3 b = glm::cross(c, t);

    // Fibonacci spiral: equal solid-angle bands in cos θ, golden-angle steps in φ.
    const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
    const double one_minus_cos = 1.0 - std::cos(alpha);
    dvec3 sum(0.0);
    for (int k = 0; k < samples; ++k) {
        const double z = 1.0 - one_minus_cos * (k + 0.5) / samples;
        const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
        const double phi = golden_angle * k;
        sum += radiance(r * std::cos(phi) * t + r * std::sin(phi) * b + z * c);
    }
    return sum / static_cast<double>(samples);
}

}  // namespace tamarin

// A deterministic, analytic environment (sky, ground, sun) in double precision, so the sphere
// map, the cube map and the equirectangular image of a comparison are all made from the same
// function, and a reference renderer can evaluate it exactly. No test depends on a download.
#pragma once

#include <glm/glm.hpp>

namespace tamarin {

// World Y is up. Radiance is linear HDR RGB. Every feature is a continuous function of the
// direction (no hard edges), so supersampled images of it converge and nothing aliases badly:
// - sky (y > 0): a hazy horizon colour blending into a deep zenith blue;
// - ground (y < 0): a warm grey-brown checker on the plane y = −1 (cells of 1 unit, point
//   p = dir / −dir.y), with softened cell edges and a contrast that fades out with distance
//   (gone beyond 6 units, i.e. within ~9.5° of the horizon);
// - horizon: smoothstep between ground and sky over |y| < 0.01;
// - sun: a disc of radiance ~20 (edge softened over ±10% of its radius) with a soft glow; sky
//   only, so a sun below the horizon is hidden by the ground;
// - orientation cues, so reflections show which way is which: the horizon haze is warm
//   (peach) towards +X and cool (teal) towards −X, and four coloured beacons stand on the
//   horizon at the cardinal azimuths, about 12° wide and 11° tall: +X red, +Z green,
//   −X magenta, −Z yellow.
struct ProceduralEnvironment {
    glm::dvec3 sun_direction = glm::normalize(glm::dvec3(0.4, 0.5, -0.75));
    double sun_angular_radius = 0.05;  // radians; ≤ 0 or non-finite: no sun at all
    double sun_radiance = 20.0;        // at the disc's centre, before the glow is added

    // Finite and NaN-free for every input: the direction is normalised, and a zero or
    // non-finite direction counts as +Y. A zero or non-finite sun_direction counts as +Y too.
    glm::dvec3 radiance(glm::dvec3 direction) const;

    // Mean radiance over a cone (uniform in solid angle) around center_dir, from `samples`
    // deterministic points on a Fibonacci spiral: a filtered reference for one texel or
    // pixel footprint. samples ≤ 1 or cone_half_angle ≤ 0 gives radiance(center_dir); the
    // half angle is clamped to π.
    glm::dvec3 radiance_average(glm::dvec3 center_dir, double cone_half_angle,
                                int samples) const;
};

}  // namespace tamarin

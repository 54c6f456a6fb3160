#include "scene/procedural_environment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "random_directions.h"

namespace tamarin {
namespace {

using glm::dvec3;

// Every sweep uses one fixed seed, so a failure reproduces.
std::vector<dvec3> random_directions(int count) { return testing::random_directions(count, 99u); }

bool finite_non_negative(const dvec3& c) {
    return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && c.r >= 0.0 &&
           c.g >= 0.0 && c.b >= 0.0;
}

double luminance(const dvec3& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }
double blueness(const dvec3& c) { return c.b / (c.r + c.g + c.b); }

// A direction at elevation `elevation` (radians) and azimuth measured from −Z towards +X.
dvec3 at(double elevation, double azimuth) {
    return {std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
            -std::cos(elevation) * std::cos(azimuth)};
}

TEST(ProceduralEnvironment, FiniteEverywhere) {
    const ProceduralEnvironment env;
    for (const dvec3& d : random_directions(20000))
        EXPECT_TRUE(finite_non_negative(env.radiance(d)));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const double big = std::numeric_limits<double>::max();
    const double tiny = std::numeric_limits<double>::denorm_min();
    const dvec3 up = env.radiance({0, 1, 0});
    for (const dvec3& d : {dvec3(0.0), dvec3(nan), dvec3(inf, 0, 0), dvec3(nan, 1, 0)})
        EXPECT_EQ(env.radiance(d), up);  // counts as +Y
    // Extreme but valid lengths are normalised, not overflowed.
    EXPECT_EQ(env.radiance({big, big, 0}), env.radiance({1, 1, 0}));
    EXPECT_EQ(env.radiance({0, -tiny, 0}), env.radiance({0, -1, 0}));
    // Near and on the horizon, and at the checker's edges.
    for (double y : {0.0, -0.0, 1e-300, -1e-300, 1e-9, -1e-9, 0.01, -0.01, -0.1, -0.1000001})
        for (double a = 0.0; a < 6.3; a += 0.1)
            EXPECT_TRUE(finite_non_negative(env.radiance({std::sin(a), y, std::cos(a)})));
    EXPECT_TRUE(finite_non_negative(env.radiance({1, -1, 0})));
    EXPECT_TRUE(finite_non_negative(env.radiance({0.5, -1, 0.5})));
    // A degenerate sun is handled too.
    ProceduralEnvironment odd;
    odd.sun_direction = dvec3(0.0);
    odd.sun_angular_radius = nan;
    EXPECT_TRUE(finite_non_negative(odd.radiance({0, 1, 0})));
    odd.sun_angular_radius = 0.05;
    odd.sun_radiance = inf;
    EXPECT_TRUE(finite_non_negative(odd.radiance({0, 1, 0})));
}

TEST(ProceduralEnvironment, Deterministic) {
    const ProceduralEnvironment a, b;
    for (const dvec3& d : random_directions(1000)) EXPECT_EQ(a.radiance(d), b.radiance(d));
    // Length does not matter.
    for (const dvec3& d : random_directions(200))
        EXPECT_EQ(a.radiance(d * 4.0), a.radiance(d));  // a power of two scales exactly
}

TEST(ProceduralEnvironment, SunIsTheBrightestDirection) {
    const ProceduralEnvironment env;
    const dvec3 sun = env.radiance(env.sun_direction);
    EXPECT_GT(luminance(sun), 19.0);
    EXPECT_LT(luminance(sun), 25.0);
    for (const dvec3& d : random_directions(20000)) {
        if (std::acos(glm::dot(d, env.sun_direction)) > 0.01) {
            EXPECT_LT(luminance(env.radiance(d)), luminance(sun));
        }
    }
    // The disc's radius: bright inside, only glow just outside.
    const dvec3 side = glm::normalize(glm::cross(env.sun_direction, dvec3(0, 1, 0)));
    auto off_sun = [&](double angle) {
        return env.radiance(std::cos(angle) * env.sun_direction + std::sin(angle) * side);
    };
    EXPECT_GT(luminance(off_sun(0.8 * env.sun_angular_radius)), 15.0);
    EXPECT_LT(luminance(off_sun(1.2 * env.sun_angular_radius)), 2.0);
    // The glow falls off smoothly.
    EXPECT_GT(luminance(off_sun(0.2)), luminance(off_sun(0.5)));
    EXPECT_GT(luminance(off_sun(0.2)), luminance(env.radiance(-env.sun_direction)));
}

TEST(ProceduralEnvironment, SkyIsBlueAboveAndGroundIsWarmBelow) {
    const ProceduralEnvironment env;
    for (double azimuth = 0.0; azimuth < 6.28; azimuth += 0.5) {
        const dvec3 sky = env.radiance(at(0.6, azimuth));
        const dvec3 ground = env.radiance(at(-0.6, azimuth));
        EXPECT_GT(blueness(sky), blueness(ground)) << azimuth;
        EXPECT_GT(ground.r, ground.b) << azimuth;  // warm grey-brown
    }
    // The zenith is a deep blue, the horizon haze light.
    const dvec3 zenith = env.radiance({0, 1, 0});
    EXPECT_GT(zenith.b, 2.0 * zenith.r);
    const dvec3 haze = env.radiance(at(0.05, 2.0));
    EXPECT_GT(luminance(haze), 2.0 * luminance(zenith));
    // Sky brightens towards the horizon without jumps.
    double previous = luminance(zenith);
    for (double e = 1.5; e > 0.3; e -= 0.05) {
        const double l = luminance(env.radiance(at(e, 2.0)));
        EXPECT_GT(l, previous - 1e-12) << e;
        previous = l;
    }
}

TEST(ProceduralEnvironment, HorizonIsContinuous) {
    const ProceduralEnvironment env;
    for (double azimuth : {0.3, 1.9, 2.6, 4.0}) {
        // Steps of 1e-4 rad across ±0.05 rad: no step changes the colour by more than a little.
        dvec3 previous = env.radiance(at(-0.05, azimuth));
        double worst = 0.0;
        for (double e = -0.05; e <= 0.05; e += 1e-4) {
            const dvec3 c = env.radiance(at(e, azimuth));
            worst = std::max(worst, glm::length(c - previous));
            previous = c;
        }
        EXPECT_LT(worst, 0.02) << azimuth;
        // But the transition is clear: sky and ground differ within a degree of the horizon.
        EXPECT_GT(glm::length(env.radiance(at(0.015, azimuth)) - env.radiance(at(-0.015, azimuth))),
                  0.1);
    }
}

TEST(ProceduralEnvironment, GroundCheckerFadesTowardsTheHorizon) {
    const ProceduralEnvironment env;
    // Straight down at (0.5, −1, 0.5) is a cell centre; (1.5, −1, 0.5) its neighbour.
    const dvec3 a = env.radiance({0.5, -1, 0.5});
    const dvec3 b = env.radiance({1.5, -1, 0.5});
    const dvec3 c = env.radiance({1.5, -1, 1.5});
    EXPECT_GT(glm::length(a - b), 0.1);
    EXPECT_LT(glm::length(a - c), 1e-12);  // diagonal cells match
    // Far away (more than 6 units) the checker has faded: neighbouring cell centres differ
    // only by the slow haze and azimuth gradients, not by the cells' contrast.
    const dvec3 far_a = env.radiance({10.5, -1, 0.5});
    const dvec3 far_b = env.radiance({11.5, -1, 0.5});
    EXPECT_LT(glm::length(far_a - far_b), 0.1 * glm::length(a - b));
    // Continuous across a cell edge (x = 1 on the plane).
    const dvec3 left = env.radiance({1.0 - 1e-7, -1, 0.5});
    const dvec3 right = env.radiance({1.0 + 1e-7, -1, 0.5});
    EXPECT_LT(glm::length(left - right), 1e-4);
}

TEST(ProceduralEnvironment, OrientationCues) {
    const ProceduralEnvironment env;
    const double e = 0.08;  // just above the horizon, inside the beacons
    const dvec3 px = env.radiance({std::cos(e), std::sin(e), 0});
    const dvec3 nx = env.radiance({-std::cos(e), std::sin(e), 0});
    const dvec3 pz = env.radiance({0, std::sin(e), std::cos(e)});
    const dvec3 nz = env.radiance({0, std::sin(e), -std::cos(e)});
    EXPECT_GT(px.r, 2.0 * px.g);  // +X red
    EXPECT_GT(pz.g, 2.0 * pz.r);  // +Z green
    EXPECT_GT(nx.r, 2.0 * nx.g);  // −X magenta
    EXPECT_GT(nx.b, 2.0 * nx.g);
    EXPECT_GT(nz.r, 2.0 * nz.b);  // −Z yellow
    EXPECT_GT(nz.g, 2.0 * nz.b);
    // Between the beacons the haze is warm towards +X and cool towards −X.
    const dvec3 warm = env.radiance(at(0.05, std::numbers::pi / 4));   // between −Z and +X
    const dvec3 cool = env.radiance(at(0.05, -std::numbers::pi / 4));  // between −Z and −X
    EXPECT_GT(warm.r / warm.b, cool.r / cool.b);
}

TEST(ProceduralEnvironment, RadianceAverage) {
    const ProceduralEnvironment env;
    const dvec3 d = glm::normalize(dvec3(0.3, 0.7, 0.2));
    EXPECT_EQ(env.radiance_average(d, 0.0, 64), env.radiance(d));
    EXPECT_EQ(env.radiance_average(d, 0.1, 1), env.radiance(d));
    // A small cone over smooth sky barely changes it; the same call gives the same answer.
    const dvec3 small = env.radiance_average(d, 0.01, 64);
    EXPECT_LT(glm::length(small - env.radiance(d)), 1e-3);
    EXPECT_EQ(env.radiance_average(d, 0.01, 64), small);
    // Averaging over a cone containing the sun's disc spreads it: dimmer than the disc,
    // brighter than the sky. The disc covers (0.05 / 0.2)² of a 0.2 cone: ~1/16 of 20.
    const dvec3 blurred = env.radiance_average(env.sun_direction, 0.2, 4096);
    EXPECT_LT(luminance(blurred), 5.0);
    EXPECT_GT(luminance(blurred), 1.0);
    // The whole sphere (half angle π) stays finite.
    EXPECT_TRUE(finite_non_negative(env.radiance_average({0, 1, 0}, 10.0, 1000)));
}

}  // namespace
}  // namespace tamarin

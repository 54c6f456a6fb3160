// The window's orbit camera: untouched it is the workspace's camera exactly; dragging and the
// wheel never reach the poles, never leave the depth range, and never produce NaN.
#include <gtest/gtest.h>

#include <cmath>

#include "window/orbit_camera.h"
#include "scene/frame_matrices.h"

namespace tamarin {
namespace {

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool finite(const glm::dmat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

CameraDesc workspace_camera() {
    CameraDesc camera;
    camera.eye = {0.0, 0.6, 3.2};
    camera.target = {0.0, 0.1, 0.0};
    return camera;
}

TEST(OrbitCamera, UntouchedItIsTheWorkspaceCamera) {
    const OrbitCamera orbit(workspace_camera());
    EXPECT_FALSE(orbit.moved());
    EXPECT_EQ(orbit.desc().eye, workspace_camera().eye);
    EXPECT_EQ(orbit.desc().up, workspace_camera().up);
}

TEST(OrbitCamera, DraggingKeepsTheDistanceAndTheTarget) {
    OrbitCamera orbit(workspace_camera());
    const double distance = glm::length(workspace_camera().eye - workspace_camera().target);
    orbit.drag(120.0, -40.0);
    const CameraDesc camera = orbit.desc();
    EXPECT_TRUE(orbit.moved());
    EXPECT_EQ(camera.target, workspace_camera().target);
    EXPECT_NEAR(glm::length(camera.eye - camera.target), distance, 1e-9);
    EXPECT_GT(glm::length(camera.eye - workspace_camera().eye), 0.1);
    // A small drag back and forth returns to the start.
    orbit.drag(-120.0, 40.0);
    EXPECT_NEAR(glm::length(orbit.desc().eye - workspace_camera().eye), 0.0, 1e-9);
}

TEST(OrbitCamera, PitchStopsShortOfThePoles) {
    for (double dy : {1e6, -1e6}) {
        OrbitCamera orbit(workspace_camera());
        orbit.drag(3.0, dy);
        EXPECT_NEAR(std::abs(orbit.pitch_degrees()), OrbitCamera::k_pitch_limit_degrees, 1e-9);
        const CameraDesc camera = orbit.desc();
        EXPECT_TRUE(finite(camera.eye));
        const glm::dmat4 view = view_matrix(camera);
        EXPECT_TRUE(finite(view)) << "dy " << dy;
        // The view direction is never parallel to up.
        const glm::dvec3 direction = glm::normalize(camera.target - camera.eye);
        EXPECT_LT(std::abs(glm::dot(direction, camera.up)), std::cos(glm::radians(0.5)));
    }
}

TEST(OrbitCamera, AWorkspaceCameraAtThePoleOrbitsWithoutNaN) {
    CameraDesc top;
    top.eye = {0.0, 3.0, 0.0};  // looking straight down: look-at's degenerate case
    top.target = {0.0, 0.0, 0.0};
    OrbitCamera orbit(top);
    orbit.zoom(1.0);
    EXPECT_TRUE(finite(view_matrix(orbit.desc())));
    for (int i = 0; i < 100; ++i) orbit.drag(37.0, 11.0);
    EXPECT_TRUE(finite(orbit.desc().eye));
    EXPECT_TRUE(finite(view_matrix(orbit.desc())));
    EXPECT_LE(std::abs(orbit.pitch_degrees()), OrbitCamera::k_pitch_limit_degrees);
}

TEST(OrbitCamera, DegenerateInputsStayFinite) {
    CameraDesc same;
    same.eye = same.target = {1.0, 1.0, 1.0};
    same.up = {0.0, 0.0, 0.0};
    OrbitCamera orbit(same);
    orbit.drag(10.0, 10.0);
    orbit.drag(std::nan(""), INFINITY);
    orbit.zoom(std::nan(""));
    EXPECT_TRUE(finite(orbit.desc().eye));
    EXPECT_TRUE(finite(view_matrix(orbit.desc())));
}

TEST(OrbitCamera, ZoomStaysWithinTheDepthRange) {
    OrbitCamera orbit(workspace_camera());
    orbit.zoom(1e4);
    EXPECT_GE(orbit.distance(), workspace_camera().near_plane * 2.0 - 1e-12);
    orbit.zoom(-1e4);
    EXPECT_LE(orbit.distance(), workspace_camera().far_plane * 0.5 + 1e-12);
    orbit.zoom(-1e6);
    EXPECT_TRUE(finite(orbit.desc().eye));
}

TEST(OrbitCamera, YawWrapsAround) {
    OrbitCamera orbit(workspace_camera());
    for (int i = 0; i < 10000; ++i) orbit.drag(1000.0, 0.0);
    EXPECT_LE(std::abs(orbit.yaw_degrees()), 180.0);
    EXPECT_TRUE(finite(orbit.desc().eye));
}

}  // namespace
}  // namespace tamarin

#include "window/orbit_camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>

namespace tamarin {

namespace {

constexpr double k_radians_per_pixel = 0.01;
constexpr double k_zoom_per_step = 0.9;
constexpr double k_epsilon = 1e-12;

double limit() { return glm::radians(OrbitCamera::k_pitch_limit_degrees); }

// Any unit vector perpendicular to unit `v`.
glm::dvec3 perpendicular(const glm::dvec3& v) {
    const glm::dvec3 axis = std::abs(v.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    return glm::normalize(glm::cross(v, axis));
}

}  // namespace

OrbitCamera::OrbitCamera(const CameraDesc& camera) : m_base(camera) {
    const double up_length = glm::length(camera.up);
    m_up = std::isfinite(up_length) && up_length > k_epsilon ? camera.up / up_length : glm::dvec3(0, 1, 0);
    const glm::dvec3 offset = camera.eye - camera.target;
    const double distance = glm::length(offset);
    m_distance = std::isfinite(distance) && distance > k_epsilon ? distance : 1.0;
    const glm::dvec3 direction = distance > k_epsilon ? offset / distance : glm::dvec3(0, 0, 1);
    const glm::dvec3 horizontal = direction - m_up * glm::dot(direction, m_up);
    // A camera looking straight along `up` has no horizontal part: any yaw-0 axis will do.
    m_forward = glm::length(horizontal) > 1e-9 ? glm::normalize(horizontal) : perpendicular(m_up);
    m_side = glm::cross(m_up, m_forward);
    m_pitch = std::asin(std::clamp(glm::dot(direction, m_up), -1.0, 1.0));
}

void OrbitCamera::drag(double dx, double dy) {
    if (!std::isfinite(dx) || !std::isfinite(dy)) return;
    // As if the near side were grabbed: dragging right turns the object right (the eye goes
    // left), dragging down tips it towards the viewer (the eye rises, to look from above).
    m_yaw = std::remainder(m_yaw - dx * k_radians_per_pixel, 2.0 * glm::pi<double>());
    m_pitch = std::clamp(m_pitch + dy * k_radians_per_pixel, -limit(), limit());
    m_moved = true;
}

void OrbitCamera::zoom(double steps) {
    if (!std::isfinite(steps)) return;
    const double nearest = std::max(m_base.near_plane * 2.0, 1e-3);
    const double farthest = std::max(m_base.far_plane * 0.5, nearest);
    m_distance = std::clamp(m_distance * std::pow(k_zoom_per_step, steps), nearest, farthest);
    m_pitch = std::clamp(m_pitch, -limit(), limit());
    m_moved = true;
}

CameraDesc OrbitCamera::desc() const {
    if (!m_moved) return m_base;
    CameraDesc camera = m_base;
    const glm::dvec3 around = std::cos(m_yaw) * m_forward + std::sin(m_yaw) * m_side;
    const glm::dvec3 direction = std::cos(m_pitch) * around + std::sin(m_pitch) * m_up;
    camera.eye = m_base.target + m_distance * direction;
    camera.up = m_up;
    return camera;
}

double OrbitCamera::yaw_degrees() const { return glm::degrees(m_yaw); }
double OrbitCamera::pitch_degrees() const { return glm::degrees(m_pitch); }

}  // namespace tamarin

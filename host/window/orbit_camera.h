// The window's orbit camera: drag to turn around the workspace camera's target, wheel to move
// towards it or away. Until the user moves it, it is exactly the workspace's camera, so a window
// shows what `tamarin replay` writes.
#pragma once

#include "workspace/workspace.h"

namespace tamarin {

class OrbitCamera {
public:
    // Pitch stops this far short of the poles, so the view direction never becomes parallel
    // to `up` (look-at would divide by zero there).
    static constexpr double k_pitch_limit_degrees = 89.0;

    OrbitCamera() : OrbitCamera(CameraDesc{}) {}
    explicit OrbitCamera(const CameraDesc& camera);

    // Turns by the cursor motion, in screen units (y grows downwards).
    void drag(double dx, double dy);
    // Wheel steps, positive towards the target; the distance stays within the depth range.
    void zoom(double steps);

    bool moved() const { return m_moved; }
    CameraDesc desc() const;
    double yaw_degrees() const;
    double pitch_degrees() const;
    double distance() const { return m_distance; }

private:
    CameraDesc m_base;
    glm::dvec3 m_up{0, 1, 0};      // unit; the orbit's axis
    glm::dvec3 m_forward{0, 0, 1}; // unit, perpendicular to m_up: yaw 0
    glm::dvec3 m_side{1, 0, 0};    // m_up × m_forward: yaw 90°
    double m_yaw = 0.0;            // radians
    double m_pitch = 0.0;          // radians, within ±k_pitch_limit_degrees once moved
    double m_distance = 1.0;
    bool m_moved = false;
};

}  // namespace tamarin

// Every matrix a shader may ask for, computed in double precision from the scene at a time t
// and converted to float once, at upload.
#pragma once

#include <glm/glm.hpp>

#include "workspace/workspace.h"

namespace tamarin {

struct FrameMatrices {
    glm::dmat4 model{1.0};
    glm::dmat4 view{1.0};
    glm::dmat4 projection{1.0};
    glm::dmat4 model_view{1.0};
    glm::dmat4 view_projection{1.0};
    glm::dmat4 model_view_projection{1.0};
    glm::dmat3 normal{1.0};        // inverse-transpose of model_view's upper 3×3
    glm::dmat3 model_normal{1.0};  // inverse-transpose of model's upper 3×3
    glm::dvec3 camera_position{0.0};
};

// T · Rz · Ry · Rx · S, where the rotation angles are rotate + spin · time (degrees).
glm::dmat4 model_matrix(const TransformDesc& transform, double time);

// Right-handed look-at. When `up` is parallel to the view direction (or zero) another up is
// chosen so the view never degenerates to NaN.
glm::dmat4 view_matrix(const CameraDesc& camera);

// OpenGL clip space (z in [-1, 1]), vertical field of view in degrees.
glm::dmat4 projection_matrix(const CameraDesc& camera, double aspect);

// The inverse-transpose of m's upper 3×3, computed with cofactors (no division by a tiny
// determinant before normalisation matters; scale-invariant up to a positive factor).
glm::dmat3 normal_matrix(const glm::dmat4& m);

FrameMatrices compute_frame_matrices(const SceneDesc& scene, double time, double aspect);

}  // namespace tamarin

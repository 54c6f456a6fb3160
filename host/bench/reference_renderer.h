// The image a technique SHOULD produce, in double precision: each pixel is the average of 4×4
// rays meeting the scene's analytic surface, each exact point coloured by the plugin's
// shade_reference(), sampling the bound textures by GL's rules (base level, bilinear, the
// binding's wrap mode) and the environment exactly. Coverage is the pixel centre's, like GL's.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "plan/technique_plan.h"

namespace tamarin {

struct ReferenceFrame {
    int width = 0, height = 0;
    std::vector<glm::dvec3> color;       // linear, row 0 = top
    std::vector<std::uint8_t> coverage;  // 1 where the ray met the surface
};

// `clamp_to_unit`: the frame is 8-bit, so the framebuffer clamps to [0, 1] and so must the
// reference. Errors: the plugin has no reference shading, or it failed.
Expected<ReferenceFrame> render_reference(const TechniquePlan& plan, const Workspace& workspace,
                                          int width, int height, double time, bool clamp_to_unit);

}  // namespace tamarin

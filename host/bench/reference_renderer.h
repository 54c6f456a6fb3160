// The image a technique SHOULD produce, in double precision: each pixel's ray meets the scene's
// analytic surface, and the plugin's shade_reference() colours the exact point, sampling the
// bound textures by GL's rules at the pixel's footprint and the environment exactly.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "render/technique_plan.h"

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

// A rendered frame against the reference image, in LINEAR colour, with the pixels on the
// silhouette reported apart: there GL's rasteriser (a tessellated mesh, sample positions) and
// the reference (the analytic surface) disagree about coverage, which is not shading error.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "image/image.h"

namespace tamarin {

struct ErrorStats {
    double max_abs = 0.0;        // largest |rendered − expected| over R, G and B
    double rmse = 0.0;           // over R, G and B of the finite pixels
    double psnr = 0.0;           // dB for a peak of 1.0 (linear); +inf when rmse is 0
    std::uint64_t pixels = 0;    // pixels in the class, the non-finite ones included
    std::uint64_t nan_or_inf = 0;  // pixels whose rendered or expected RGB is not finite:
                                   // counted here and left out of max_abs, rmse and psnr
};

struct FrameError {
    ErrorStats interior, silhouette, all;
};

enum class PixelClass : std::uint8_t { background, interior, silhouette };

// Per pixel (row 0 = top): SILHOUETTE when the pixel's coverage differs from any of its (up
// to 8, inside the image) neighbours'; INTERIOR when it and all of them are covered;
// BACKGROUND when it and all of them are not. `coverage` is non-zero where the reference ray
// hit the surface; a short vector counts as uncovered beyond its end.
std::vector<PixelClass> classify_coverage(const std::vector<std::uint8_t>& coverage, int width,
                                          int height);

// `rendered` is the GL frame (u8 sRGB is decoded, u8 linear / 255, f32 as is; the first three
// channels, grey as RGB). The expected value of a covered pixel is reference[i] (linear RGB,
// row 0 = top); of an uncovered pixel it is clear_color_linear (reference[i] is not read).
// Interior and silhouette pixels count in their class and in `all`; background pixels only
// in `all`. When reference or coverage does not hold width × height entries, or the frame
// is empty, nothing is compared and every class reports max_abs = rmse = +inf, psnr = −inf.
FrameError compare_with_reference(const Image& rendered, const std::vector<glm::dvec3>& reference,
                                  const std::vector<std::uint8_t>& coverage,
                                  glm::dvec3 clear_color_linear);

}  // namespace tamarin

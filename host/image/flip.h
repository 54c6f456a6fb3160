// ꟻLIP for LDR images (Andersson, Nilsson, Akenine-Möller, Oskarsson, Åström, Fairchild 2020,
// "FLIP: A Difference Evaluator for Alternating Images"), implemented from the paper: the
// per-pixel error a viewer sees when flipping between a reference and a test image, in [0, 1],
// for a display seen at a given number of pixels per degree. No GL.
//
// [SECTION] colour pipeline: sRGB → linear RGB → XYZ → YyCxCz, each channel filtered by its
//           contrast sensitivity function (a sum of Gaussians, per pixels per degree), back to
//           linear RGB clamped to [0, 1], → CIELAB, Hunt-adjusted (a, b scaled by 0.01·L), HyAB
//           distance, raised to q_c = 0.7 and mapped to [0, 1] with p_c = 0.4, p_t = 0.95
//           against the distance from green to blue.
// [SECTION] feature pipeline: edges (first derivative of a Gaussian) and points (second
//           derivative) of the normalised luminance, σ = 0.5 · 0.082° · ppd; the larger of the
//           edge and point magnitude differences, /√2, raised to q_f = 0.5.
// [SECTION] combination: colour error ^ (1 − feature error); pooling (mean, percentiles);
//           the magma heat map.
#pragma once

#include <string>
#include <vector>

#include "core/expected.h"
#include "image/image.h"

namespace tamarin {

// Pixels per degree of visual angle for a monitor `width_m` wide with `pixels` columns seen from
// `distance_m`. The paper's default viewer (0.7 m from a 0.7 m wide 3840-pixel monitor) gives
// 67.02.
double flip_pixels_per_degree(double distance_m, double width_m, double pixels);

struct FlipMap {
    int width = 0, height = 0;
    std::vector<float> error;  // row-major, top row first, each in [0, 1]
    double mean() const;
    // The value below which `percentile` (0..100) percent of the pixels lie (nearest rank).
    double percentile(double percentile) const;
};

// The FLIP error of `test` against `reference` (same size; 8-bit sRGB or float linear, 1 to 4
// channels; alpha ignored; float values clamped to [0, 1] as LDR).
Expected<FlipMap> flip_error(const Image& reference, const Image& test, double pixels_per_degree);

// The magma colour map at t in [0, 1] (black-purple through red-orange to pale yellow), 8-bit
// sRGB: the nine colours of matplotlib's magma at t = 0, 1/8, …, 1, linearly interpolated.
void magma(double t, unsigned char rgb[3]);

// The error map as an 8-bit RGB heat map through magma, as the paper shows FLIP.
Image flip_heatmap(const FlipMap& map);

// --metric flip: what a frame must meet to pass. The mean alone can pass an emptied image (a
// small object gone from a large frame), so the largest per-channel difference is a guard.
struct FlipThresholds {
    double mean = 0.05;      // largest mean FLIP error
    double max_abs = 0.5;    // largest per-channel absolute difference, in [0, 1]
    double pixels_per_degree = 67.0206;
    std::vector<double> percentiles = {50, 95, 99};  // reported, not judged
};

struct FlipVerdict {
    bool pass = false;
    std::string reason;  // "" when it passes
};
FlipVerdict judge_flip(double flip_mean, double max_abs_difference, const FlipThresholds& thresholds);

}  // namespace tamarin

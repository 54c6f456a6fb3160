// replay --metric flip: a frame judged by its ꟻLIP error against the golden (image/flip.h), with
// the largest per-channel difference as a guard, and the heat map written beside a failure.
#pragma once

#include "app/compare_report.h"
#include "image/flip.h"

namespace tamarin {

// Fills result's FLIP fields; on failure sets result.message and writes frame_NNNN.flip.png
// beside result.image. Returns whether the frame passes.
bool flip_compare(const Image& actual, const Image& golden, double max_abs_difference,
                  const FlipThresholds& thresholds, FrameComparison& result);

}  // namespace tamarin

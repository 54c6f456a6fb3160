// Buffers as results, like frames: `replay --dump-buffers` writes every declared buffer after
// every frame as its raw bytes (frame_NNNN.bin) and a typed, readable form decoded with the
// block's reflection (frame_NNNN.txt: "values[3] = 17", "particles[0].position = (1, 2, 3, 1)"),
// both atomically, under OUT/<technique>/buffers/<name>/; with --compare each .bin is compared
// with GOLDEN/<technique>/buffers/<name>/frame_NNNN.bin, integers exactly and floats within a
// tolerance, and the outcome joins the frames' in the JSON / JUnit report.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/compare_report.h"

namespace tamarin {

class TechniqueRenderer;

struct BufferDumpOptions {
    std::filesystem::path out;                     // OUT/<technique>/… is written (the --out folder)
    std::optional<std::filesystem::path> compare;  // GOLDEN: compare each buffer with its golden
    std::optional<std::filesystem::path> goldens;  // --update-goldens: write the .bin there too
    // Floats agree when |actual − golden| <= tolerance × max(1, |golden|): absolute near zero,
    // relative above one.
    double tolerance = 1e-5;
};

// The buffers of `technique` after frame `frame`: written, and compared when asked. Each
// comparison (or write error) is appended to `results` as a frame of "<technique>.buffer.<name>".
// False when a write failed.
bool dump_buffers(TechniqueRenderer& technique, int frame, const BufferDumpOptions& options,
                  const FrameComparison& frame_entry, std::vector<FrameComparison>& results);

}  // namespace tamarin

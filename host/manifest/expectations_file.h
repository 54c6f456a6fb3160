// replay --expectations FILE: the frames known to fail, or known to flake, on a device, each with
// its reason, as Mesa's CI keeps per-driver lists of expected failures and flakes.
//
//   [[expectation]]
//   technique = "cube_map"         # required
//   frame = 2                      # optional: every frame
//   workspace = "gallery"          # optional: every workspace of the suite
//   device = "mesa-llvmpipe"       # optional: every device (the device key of the report)
//   status = "failure"             # or "flake"
//   reason = "seam filtering differs on llvmpipe"   # required
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/expected.h"

namespace tamarin {

enum class ExpectedStatus { failure, flake };

struct Expectation {
    std::string workspace;  // "" = any
    std::string technique;
    std::optional<int> frame;
    std::string device;     // "" = any
    ExpectedStatus status = ExpectedStatus::failure;
    std::string reason;
    std::string file;       // where the entry is, for the report and for an unexpected pass
    int line = 0;
};

struct Expectations {
    std::vector<Expectation> entries;
    // The first entry that matches, or null.
    const Expectation* find(const std::string& workspace, const std::string& technique, int frame,
                            const std::string& device) const;
};

// Errors name the file, line and column, and what was expected.
Expected<Expectations> load_expectations(const std::filesystem::path& file);

}  // namespace tamarin

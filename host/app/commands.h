// The tamarin subcommands. Each returns the process exit code (see session.h).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "app/session.h"

namespace tamarin {

struct ReplayOptions {
    SessionOptions session;
    std::filesystem::path out;            // "" = ./out/<workspace name>
    std::optional<int> frames;            // overrides [replay] frames
    std::optional<std::filesystem::path> compare;
    double tolerance = 1.5 / 255.0;
};

int replay_command(const ReplayOptions& options);

struct RunOptions {
    SessionOptions session;
    std::filesystem::path screenshot_dir;  // "" = ./out/<workspace name>
};

int run_command(const RunOptions& options);

}  // namespace tamarin

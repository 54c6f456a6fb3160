// replay's flags for where its frames go (video/frame_output.h): --video, --stream, --codec,
// --fps, --quality, --lossless, --range. Declared here so the command table only calls this.
#pragma once

#include <CLI/CLI.hpp>

#include "video/frame_output.h"
#include "video/video_recorder.h"

namespace tamarin {

void add_frame_output_options(CLI::App& replay, FrameOutputOptions& output);
// run's recording (key V): --record, --record-fps, --record-seconds.
void add_recording_options(CLI::App& run, RecordingOptions& recording);

}  // namespace tamarin

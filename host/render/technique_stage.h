// The watchdog's stages of a technique (core/stage_reporter.h): the technique is what is blamed
// and left out when its build or one of its frames overruns its budget or takes the process down.
#pragma once

#include <string>

#include "core/stage_reporter.h"

namespace tamarin {

inline std::string technique_subject(const std::string& technique) { return "technique '" + technique + "'"; }

inline StageLabel build_stage(const std::string& technique) {
    return {StageBudget::compile, technique_subject(technique), "build", "while it was being built"};
}

// Loading a technique's plugin and calling its describe(): the technique is blamed.
inline StageLabel plan_stage(const std::string& technique) {
    return {StageBudget::compile, technique_subject(technique), "load its plugin and describe its passes",
            "while its plugin was loaded and described"};
}

// Importing the scene's model: the file is blamed, and the workspace fails with it named.
inline std::string model_subject(const std::string& file) { return "the model '" + file + "'"; }
inline StageLabel model_stage(const std::string& file) {
    return {StageBudget::compile, model_subject(file), "import", "while it was being imported"};
}

inline StageLabel frame_stage(const std::string& technique, long frame) {
    const std::string n = std::to_string(frame);
    return {StageBudget::frame, technique_subject(technique), "draw frame " + n, "in frame " + n};
}

}  // namespace tamarin

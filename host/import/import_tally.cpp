#include "import/import_tally.h"

namespace tamarin::import {

std::string ImportTally::text() const {
    std::string out;
    auto line = [&](const char* what, const Count& count) {
        if (count.carried == 0 && count.lost == 0) return;
        out += std::string(what) + ": " + std::to_string(count.carried) + " carried over, " + std::to_string(count.lost) +
               " not\n";
    };
    line("effects", effects);
    line("passes", passes);
    line("values", values);
    line("textures", textures);
    line("models", models);
    line("render states", render_states);
    line("sampler states", sampler_states);
    return out;
}

}  // namespace tamarin::import

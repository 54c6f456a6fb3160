// What an import carried over and what it could not, counted per category for the end of the
// report ("textures: 3 carried over, 1 stood in for"): the warnings say which and why, this
// says how much of the project arrived.
#pragma once

#include <string>

namespace tamarin::import {

struct ImportTally {
    struct Count {
        int carried = 0, lost = 0;
    };
    Count effects;         // techniques written / effects skipped (DirectX, nothing to draw)
    Count passes;          // passes written / left out (disabled, no shaders)
    Count values;          // uniforms given the project's value or a semantic / left at zero
    Count textures;        // samplers bound to the project's image or target / to a stand-in
    Count models;          // model files copied / replaced by a built-in mesh
    Count render_states;   // pass states applied / left at GL's default
    Count sampler_states;  // texture object states applied / left at GL's default

    // One line per category that occurs: "passes: 2 carried over, 1 not".
    std::string text() const;
};

}  // namespace tamarin::import

// Whether GL_TIME_ELAPSED means what it says on this context's renderer.
#pragma once

namespace tamarin::gl {

// False on a CPU rasteriser: it answers GL_TIME_ELAPSED with the time to record the commands,
// not to run them (llvmpipe, Mesa 22.3: 0.002 ms for a 256² frame whose glFinish takes 0.2 ms,
// and anywhere in between when its threads happen to finish early). Needs a current context.
bool timer_measures_rasterisation();

}  // namespace tamarin::gl

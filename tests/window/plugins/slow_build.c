/* solid's full-screen pass, whose describe() does not return until the file named by
 * $TAMARIN_TEST_RELEASE exists (at most 60 s): a plugin that is slow to build, as one that
 * generates data or compiles at load time is, which makes the window's first build last as long
 * as the test needs to look at it. */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

#include "tamarin/plugin.h"

static const tam_pass_desc k_passes[] = {
    {.name = "main", .vertex_shader = "test/uv.vert", .fragment_shader = "test/tint.frag",
     .geometry = TAM_GEOMETRY_FULLSCREEN},
};

static tam_result describe(const tam_host* host, tam_technique_desc* out) {
    (void)host;
    const char* release = getenv("TAMARIN_TEST_RELEASE");
    const struct timespec tenth = {0, 100 * 1000 * 1000};
    for (int i = 0; release && i < 600 && access(release, F_OK) != 0; ++i) nanosleep(&tenth, NULL);
    out->description = "test: a full-screen pass, described once $TAMARIN_TEST_RELEASE exists";
    out->passes = k_passes;
    out->pass_count = TAM_ARRAY_COUNT(k_passes);
    return TAM_OK;
}

TAM_DEFINE_PLUGIN("slow_build", describe)

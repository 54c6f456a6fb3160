/* One full-screen pass and nothing else: the watch tests give it their own shaders, which
 * paint solid colours that an image check can tell apart. */
#include "tamarin/plugin.h"

static const tam_pass_desc k_passes[] = {
    {.name = "main", .vertex_shader = "test/uv.vert", .fragment_shader = "test/tint.frag",
     .geometry = TAM_GEOMETRY_FULLSCREEN},
};

static tam_result describe(const tam_host* host, tam_technique_desc* out) {
    (void)host;
    out->description = "test: a full-screen pass for the workspace's own shaders";
    out->passes = k_passes;
    out->pass_count = TAM_ARRAY_COUNT(k_passes);
    return TAM_OK;
}

TAM_DEFINE_PLUGIN("solid", describe)

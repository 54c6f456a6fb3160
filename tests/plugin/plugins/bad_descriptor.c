/* A pass without a fragment shader: describe() succeeds but validation must reject it. */
#include "test_plugin_common.h"
static const tam_pass_desc k_passes[] = {{.vertex_shader = "test/uv.vert"}};
static tam_result describe(const tam_host* h, tam_technique_desc* d) {
    (void)h;
    d->passes = k_passes;
    d->pass_count = 1;
    return TAM_OK;
}
TEST_PLUGIN_TABLE("bad_descriptor", describe);
TAM_EXPORT const tam_plugin* tam_get_plugin(uint32_t v) { (void)v; return &k_plugin; }

/* Test: the scene's mesh drawn twice, red, then green lifted slightly towards the camera, so
 * a correct depth test shows only green. For depth-precision tests. */
#include "test_plugin_common.h"
static const tam_pass_desc k_passes[] = {
    {.name = "back", .vertex_shader = "test/layer.vert", .fragment_shader = "test/red.frag"},
    {.name = "front", .clear = TAM_CLEAR_NONE, .vertex_shader = "test/layer_front.vert",
     .fragment_shader = "test/green.frag"},
};
static const tam_uniform_desc k_uniforms[] = {
    {.name = "u_model", .type = TAM_TYPE_MAT4, .semantic = TAM_SEMANTIC_MODEL},
    {.name = "u_view_projection", .type = TAM_TYPE_MAT4, .semantic = TAM_SEMANTIC_VIEW_PROJECTION},
    {.name = "u_lift", .type = TAM_TYPE_FLOAT},
    {.name = "u_front_lift", .type = TAM_TYPE_FLOAT, .default_value = {0.01f}},
};
static tam_result describe(const tam_host* h, tam_technique_desc* d) {
    (void)h;
    d->passes = k_passes;
    d->pass_count = 2;
    d->uniforms = k_uniforms;
    d->uniform_count = sizeof k_uniforms / sizeof k_uniforms[0];
    d->uniform_size = sizeof k_uniforms[0];  /* the stride: this header's size */
    return TAM_OK;
}
TEST_PLUGIN_TABLE("two_layers", describe);
TAM_EXPORT const tam_plugin* tam_get_plugin(uint32_t v) { (void)v; return &k_plugin; }

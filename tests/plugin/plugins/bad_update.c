/* update() sets a uniform it never declared; the sink must refuse it. */
#include "test_plugin_common.h"
static const tam_pass_desc k_passes[] = {
    {.vertex_shader = "test/uv.vert", .fragment_shader = "test/tint.frag"}};
static tam_result describe(const tam_host* h, tam_technique_desc* d) {
    (void)h;
    d->passes = k_passes;
    d->pass_count = 1;
    return TAM_OK;
}
static tam_result create(const tam_host* h, void** out) { (void)h; *out = 0; return TAM_OK; }
static void destroy(void* s) { (void)s; }
static tam_result update(void* s, const tam_frame* f, const tam_uniform_sink_api* api,
                         tam_uniform_sink* sink) {
    const float x = 1.0f;
    (void)s; (void)f;
    return api->set_floats(sink, "u_never_declared", &x, 1);
}
static const tam_plugin k_plugin = {
    .struct_size = sizeof(tam_plugin), .abi_version = TAM_PLUGIN_ABI_VERSION, .name = "bad_update",
    .describe = describe, .create = create, .destroy = destroy, .update = update};
TAM_EXPORT const tam_plugin* tam_get_plugin(uint32_t v) { (void)v; return &k_plugin; }

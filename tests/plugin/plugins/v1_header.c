/* Built against the frozen ABI v1 header of 2026-12-12 (tests/plugin/abi/v1_2026_12_12), before
 * the element sizes, default_generator and the sink's struct_size were appended: its
 * tam_technique_desc is shorter, its textures name their default image by string, and it sets
 * a value uniform in update(). The current host must load, describe and update it unchanged. */
#include <stdlib.h>

#include "tamarin/plugin.h"

#ifdef TAM_PASS_DESC_V1_SIZE
#error "v1_header.c must be compiled against the frozen v1 header, not the current one"
#endif

static const tam_pass_desc k_passes[] = {
    {.name = "first", .vertex_shader = "test/uv.vert", .fragment_shader = "test/tint.frag"},
    {.name = "second", .vertex_shader = "test/uv.vert", .fragment_shader = "test/tint.frag",
     .blend = TAM_BLEND_ADDITIVE, .clear = TAM_CLEAR_NONE},
};
static const tam_uniform_desc k_uniforms[] = {
    {.name = "u_mvp", .type = TAM_TYPE_MAT4, .semantic = TAM_SEMANTIC_MODEL_VIEW_PROJECTION},
    {.name = "u_tint", .type = TAM_TYPE_VEC4, .default_value = {0.25f, 0.5f, 0.75f, 1.0f}},
    {.name = "u_gain", .type = TAM_TYPE_FLOAT, .default_value = {2}, .min_value = 0, .max_value = 4},
};
static const tam_texture_desc k_textures[] = {
    {.sampler = "tex", .default_image = "generate:checker"},
    {.sampler = "env", .kind = TAM_TEXTURE_CUBE, .default_image = "generate:environment",
     .filter = TAM_FILTER_NEAREST},
};

static tam_result describe(const tam_host* h, tam_technique_desc* d) {
    (void)h;
    d->description = "test: built against the v1 header of 2026-12-12";
    d->passes = k_passes;
    d->pass_count = 2;
    d->uniforms = k_uniforms;
    d->uniform_count = 3;
    d->textures = k_textures;
    d->texture_count = 2;
    return TAM_OK;
}
static int g_state;
static tam_result create(const tam_host* h, void** out) {
    (void)h;
    *out = &g_state;
    return TAM_OK;
}
static void destroy(void* s) { (void)s; }
static tam_result update(void* s, const tam_frame* f, const tam_uniform_sink_api* api,
                         tam_uniform_sink* sink) {
    (void)s;
    const float gain = (float)(f->index % 4);
    return api->set_floats(sink, "u_gain", &gain, 1);
}
static const tam_plugin k_plugin = {
    .struct_size = sizeof(tam_plugin), .abi_version = TAM_PLUGIN_ABI_VERSION, .name = "v1_header",
    .describe = describe, .create = create, .destroy = destroy, .update = update};
TAM_EXPORT const tam_plugin* tam_get_plugin(uint32_t v) {
    return v == TAM_PLUGIN_ABI_VERSION ? &k_plugin : 0;
}

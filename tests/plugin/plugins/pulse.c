/* A well-formed plugin with state and update(): u_tint pulses with time, u_unused is declared
 * but read by no shader, and u_gain is a ranged value uniform. Used by the GL tests. */
#include <math.h>
#include <stdlib.h>
#include "test_plugin_common.h"

typedef struct pulse_state { int frames_seen; } pulse_state;

static const tam_pass_desc k_passes[] = {
    {.name = "main", .vertex_shader = "test/uv.vert", .fragment_shader = "test/tint.frag"}};
static const tam_uniform_desc k_uniforms[] = {
    {.name = "u_mvp", .type = TAM_TYPE_MAT4, .semantic = TAM_SEMANTIC_MODEL_VIEW_PROJECTION},
    {.name = "u_tint", .type = TAM_TYPE_VEC4, .default_value = {1, 1, 1, 1}},
    {.name = "u_gain", .type = TAM_TYPE_FLOAT, .default_value = {1}, .min_value = 0, .max_value = 4},
    {.name = "u_unused", .type = TAM_TYPE_FLOAT},
};
static const tam_texture_desc k_textures[] = {{.sampler = "tex", .default_image = "generate:checker"}};

static tam_result describe(const tam_host* h, tam_technique_desc* d) {
    (void)h;
    d->description = "test: tinted texture that pulses with time";
    d->passes = k_passes;
    d->pass_count = 1;
    d->uniforms = k_uniforms;
    d->uniform_count = sizeof k_uniforms / sizeof k_uniforms[0];
    d->uniform_size = sizeof k_uniforms[0];  /* the stride: this header's size */
    d->textures = k_textures;
    d->texture_count = 1;
    return TAM_OK;
}
static tam_result create(const tam_host* h, void** out) {
    (void)h;
    *out = calloc(1, sizeof(pulse_state));
    return *out ? TAM_OK : TAM_ERROR_OUT_OF_MEMORY;
}
static void destroy(void* s) { free(s); }
static tam_result update(void* s, const tam_frame* f, const tam_uniform_sink_api* api,
                         tam_uniform_sink* sink) {
    pulse_state* state = (pulse_state*)s;
    const float level = (float)(0.5 + 0.5 * cos(f->time));
    const float tint[4] = {level, 1.0f, 1.0f, 1.0f};
    state->frames_seen++;
    return api->set_floats(sink, "u_tint", tint, 4);
}
static const tam_plugin k_plugin = {
    .struct_size = sizeof(tam_plugin), .abi_version = TAM_PLUGIN_ABI_VERSION, .name = "pulse",
    .describe = describe, .create = create, .destroy = destroy, .update = update};
TAM_EXPORT const tam_plugin* tam_get_plugin(uint32_t v) {
    return v == TAM_PLUGIN_ABI_VERSION ? &k_plugin : 0;
}

/* A technique that fails every other run, for the flake tests: each create() reads and bumps a
 * counter in the file $TAMARIN_TEST_FLAKY_COUNTER, and on odd counts shifts the texture by a
 * third of a cell, so that frame no longer matches a golden made on an even count. */
#include <stdio.h>
#include <stdlib.h>

#include "tamarin/plugin.h"
#include "tamarin/plugin_helpers.h"

typedef struct flaky_state { int shifted; } flaky_state;

static const tam_pass_desc k_passes[] = {
    {.name = "main", .vertex_shader = "basic_texture/basic_texture.vert",
     .fragment_shader = "basic_texture/basic_texture.frag"}};
static const tam_uniform_desc k_uniforms[] = {
    {.name = "u_model_view_projection", .type = TAM_TYPE_MAT4, .semantic = TAM_SEMANTIC_MODEL_VIEW_PROJECTION},
    {.name = "u_texcoord_scale", .type = TAM_TYPE_VEC2, .default_value = {1.0f, 1.0f}},
    {.name = "u_texcoord_offset", .type = TAM_TYPE_VEC2},
};
static const tam_texture_desc k_textures[] = {{.sampler = "tex", .default_generator = TAM_GENERATOR_CHECKER}};

static tam_result describe(const tam_host* h, tam_technique_desc* d) {
    (void)h;
    return TAM_SET_TECHNIQUE(d, "test: passes on even runs, fails on odd ones", k_passes, k_uniforms, k_textures);
}

static int next_count(void) {
    const char* file = getenv("TAMARIN_TEST_FLAKY_COUNTER");
    int count = 0;
    if (!file) return 0;
    FILE* in = fopen(file, "r");
    if (in) {
        if (fscanf(in, "%d", &count) != 1) count = 0;
        fclose(in);
    }
    FILE* out = fopen(file, "w");
    if (out) {
        fprintf(out, "%d\n", count + 1);
        fclose(out);
    }
    return count;
}

static tam_result create(const tam_host* h, void** out) {
    (void)h;
    flaky_state* state = (flaky_state*)calloc(1, sizeof(flaky_state));
    if (!state) return TAM_ERROR_OUT_OF_MEMORY;
    state->shifted = next_count() % 2;
    *out = state;
    return TAM_OK;
}
static void destroy(void* s) { free(s); }
static tam_result update(void* s, const tam_frame* f, const tam_uniform_sink_api* api, tam_uniform_sink* sink) {
    (void)f;
    const flaky_state* state = (const flaky_state*)s;
    const float offset[2] = {state->shifted ? 0.37f : 0.0f, state->shifted ? 0.21f : 0.0f};
    return api->set_floats(sink, "u_texcoord_offset", offset, 2);
}
static const tam_plugin k_plugin = {
    .struct_size = sizeof(tam_plugin), .abi_version = TAM_PLUGIN_ABI_VERSION, .name = "flaky",
    .describe = describe, .create = create, .destroy = destroy, .update = update};
TAM_EXPORT const tam_plugin* tam_get_plugin(uint32_t v) {
    return v == TAM_PLUGIN_ABI_VERSION ? &k_plugin : 0;
}

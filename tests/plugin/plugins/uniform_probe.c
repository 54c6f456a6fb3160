/* Test: a fullscreen pass whose fragment shader turns each check on its uniforms into one band
 * of pixels, green where the value arrived as written and red where it did not. The plugin's
 * own uniforms exercise the ABI's exact defaults, arrays and update()'s set_doubles; workspaces
 * replace the fragment shader to check their own values. u_time is TIME with a period of 2π in
 * double, for the large-time test. */
#include "tamarin/plugin_helpers.h"

static const tam_pass_desc k_passes[] = {
    {.name = "probe", .vertex_shader = "probe/fullscreen.vert", .fragment_shader = "probe/plugin_values.frag",
     .geometry = TAM_GEOMETRY_FULLSCREEN, .depth = TAM_DEPTH_OFF, .cull = TAM_CULL_NONE}};

static const double k_big[] = {1270617403.0};
static const double k_weights[] = {0.25, 0.5, 0.75};
static const double k_offsets[] = {-1, -1, 0, -1, 1, -1};
static const tam_uniform_desc k_uniforms[] = {
    {.name = "u_big", .type = TAM_TYPE_INT, .defaults = k_big, .default_count = 1},
    {.name = "u_weights", .type = TAM_TYPE_FLOAT, .array_length = 3, .defaults = k_weights, .default_count = 3},
    {.name = "u_offsets", .type = TAM_TYPE_VEC2, .array_length = 3, .defaults = k_offsets, .default_count = 6},
    {.name = "u_counter", .type = TAM_TYPE_UVEC2},
    {.name = "u_time", .type = TAM_TYPE_FLOAT, .semantic = TAM_SEMANTIC_TIME, .period = 6.2831855f,
     .period_exact = 2.0 * 3.14159265358979323846},
};

static tam_result describe(const tam_host* h, tam_technique_desc* d) {
    (void)h;
    d->description = "test: checks on uniform values, one band per check";
    const tam_result passes = TAM_SET_PASSES(d, k_passes);
    return passes != TAM_OK ? passes : TAM_SET_UNIFORMS(d, k_uniforms);
}

static int k_state;
static tam_result create(const tam_host* h, void** out) {
    (void)h;
    *out = &k_state;
    return TAM_OK;
}
static void destroy(void* s) { (void)s; }

/* Above 2^32 - 2^24: a float would round it to 4000000000. */
static tam_result update(void* s, const tam_frame* f, const tam_uniform_sink_api* api, tam_uniform_sink* sink) {
    (void)s;
    (void)f;
    if (api->struct_size < offsetof(tam_uniform_sink_api, set_doubles) + sizeof(api->set_doubles))
        return TAM_ERROR_UNSUPPORTED;
    const double counter[2] = {4000000001.0, 7.0};
    return api->set_doubles(sink, "u_counter", counter, 2);
}

static const tam_plugin k_plugin = {
    .struct_size = sizeof(tam_plugin), .abi_version = TAM_PLUGIN_ABI_VERSION, .name = "uniform_probe",
    .describe = describe, .create = create, .destroy = destroy, .update = update};
TAM_EXPORT const tam_plugin* tam_get_plugin(uint32_t v) { return v == TAM_PLUGIN_ABI_VERSION ? &k_plugin : 0; }

/* Builds of one plugin, "swap", that a test installs over each other while `tamarin watch` runs:
 * SWAP_RED and SWAP_BLUE differ in u_color's default; SWAP_WRONG_ABI speaks ABI 99, as a
 * plugin built against another host would. u_green is for the workspace to set: its value must
 * survive a plugin reload. */
#include "tamarin/plugin.h"

#if defined(SWAP_RED)
#define SWAP_COLOR {1.0f, 0.0f, 0.0f, 1.0f}
#define SWAP_ABI TAM_PLUGIN_ABI_VERSION
#elif defined(SWAP_BLUE)
#define SWAP_COLOR {0.0f, 0.0f, 1.0f, 1.0f}
#define SWAP_ABI TAM_PLUGIN_ABI_VERSION
#elif defined(SWAP_WRONG_ABI)
#define SWAP_COLOR {0.0f, 1.0f, 0.0f, 1.0f}
#define SWAP_ABI 99u
#else
#error "define SWAP_RED, SWAP_BLUE or SWAP_WRONG_ABI"
#endif

static const tam_pass_desc k_passes[] = {
    {.name = "main", .vertex_shader = "test/uv.vert", .fragment_shader = "test/tint.frag",
     .geometry = TAM_GEOMETRY_FULLSCREEN},
};

static const tam_uniform_desc k_uniforms[] = {
    {.name = "u_color", .type = TAM_TYPE_VEC4, .default_value = SWAP_COLOR},
    {.name = "u_green", .type = TAM_TYPE_FLOAT, .default_value = {0.0f}, .min_value = 0.0f,
     .max_value = 1.0f},
};

static tam_result describe(const tam_host* host, tam_technique_desc* out) {
    (void)host;
    out->description = "test: a solid colour that differs between builds";
    out->passes = k_passes;
    out->pass_count = TAM_ARRAY_COUNT(k_passes);
    out->uniforms = k_uniforms;
    out->uniform_count = TAM_ARRAY_COUNT(k_uniforms);
    out->uniform_size = sizeof k_uniforms[0];  /* the stride: this header's size */
    return TAM_OK;
}

static const tam_plugin k_plugin = {.struct_size = sizeof(tam_plugin), .abi_version = SWAP_ABI,
                                    .name = "swap", .describe = describe};

TAM_EXPORT const tam_plugin* tam_get_plugin(uint32_t host_abi_version) {
    (void)host_abi_version; /* the wrong-ABI build answers anyway: the host must refuse it */
    return &k_plugin;
}

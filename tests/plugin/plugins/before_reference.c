/* Built as if against the header before shade_reference was appended: its table ends at
 * TAM_PLUGIN_V1_BASE_SIZE. The host must load it and simply find no reference shading. */
#include "test_plugin_common.h"
static const tam_pass_desc k_passes[] = {{.vertex_shader = "test/uv.vert", .fragment_shader = "test/tint.frag"}};
static tam_result describe(const tam_host* h, tam_technique_desc* d) {
    (void)h;
    d->passes = k_passes;
    d->pass_count = 1;
    return TAM_OK;
}
/* The trailing field holds garbage the host must not read. */
static tam_result garbage(const tam_reference_sample* s, const tam_reference_api* a,
                          tam_reference_context* c, double out[3]) {
    (void)s; (void)a; (void)c; (void)out;
    return TAM_ERROR_FAILED;
}
static const tam_plugin k_plugin = {.struct_size = (uint32_t)TAM_PLUGIN_V1_BASE_SIZE,
                                    .abi_version = TAM_PLUGIN_ABI_VERSION,
                                    .name = "before_reference", .describe = describe,
                                    .shade_reference = garbage};
TAM_EXPORT const tam_plugin* tam_get_plugin(uint32_t v) { (void)v; return &k_plugin; }

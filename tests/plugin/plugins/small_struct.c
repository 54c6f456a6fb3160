/* Claims a table smaller than ABI v1's: built against a header the host does not know. */
#include "test_plugin_common.h"
static tam_result describe(const tam_host* h, tam_technique_desc* d) { (void)h; (void)d; return TAM_OK; }
static const tam_plugin k_plugin = {.struct_size = 8u, .abi_version = TAM_PLUGIN_ABI_VERSION,
                                    .name = "small_struct", .describe = describe};
TAM_EXPORT const tam_plugin* tam_get_plugin(uint32_t v) { (void)v; return &k_plugin; }

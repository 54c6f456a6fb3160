/* Speaks ABI 99: the host must refuse it, naming both versions. */
#include "test_plugin_common.h"
static tam_result describe(const tam_host* h, tam_technique_desc* d) { (void)h; (void)d; return TAM_OK; }
static const tam_plugin k_plugin = {.struct_size = sizeof(tam_plugin), .abi_version = 99u,
                                    .name = "wrong_abi", .describe = describe};
TAM_EXPORT const tam_plugin* tam_get_plugin(uint32_t v) { (void)v; return &k_plugin; }

/* The file is name_mismatch.so but the table says another name. */
#include "test_plugin_common.h"
static tam_result describe(const tam_host* h, tam_technique_desc* d) { (void)h; (void)d; return TAM_OK; }
TEST_PLUGIN_TABLE("someone_else", describe);
TAM_EXPORT const tam_plugin* tam_get_plugin(uint32_t v) { (void)v; return &k_plugin; }

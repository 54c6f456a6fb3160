/* describe() logs why and fails. */
#include "test_plugin_common.h"
static tam_result describe(const tam_host* h, tam_technique_desc* d) {
    (void)d;
    h->log(h->log_user, TAM_LOG_ERROR, "no GPU feature X");
    return TAM_ERROR_UNSUPPORTED;
}
TEST_PLUGIN_TABLE("failing_describe", describe);
TAM_EXPORT const tam_plugin* tam_get_plugin(uint32_t v) { (void)v; return &k_plugin; }

/* Returns NULL for every host ABI. */
#include "test_plugin_common.h"
TAM_EXPORT const tam_plugin* tam_get_plugin(uint32_t v) { (void)v; return 0; }

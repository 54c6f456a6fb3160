/* Shared pieces of the test plugins: a valid single-pass description they can break. */
#ifndef TAMARIN_TEST_PLUGIN_COMMON_H
#define TAMARIN_TEST_PLUGIN_COMMON_H
#include "tamarin/plugin.h"

#define TEST_PLUGIN_TABLE(NAME, DESCRIBE) \
    static const tam_plugin k_plugin = {  \
        .struct_size = sizeof(tam_plugin), \
        .abi_version = TAM_PLUGIN_ABI_VERSION, \
        .name = NAME, \
        .describe = DESCRIBE, \
    }

#endif

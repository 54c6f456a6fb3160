/* describe() misbehaves as $TAMARIN_TEST_MISBEHAVE says: "segv" (default), "abort" or "exit".
 * The host must fail this plugin's technique with a message and go on with the others. */
#include <stdlib.h>
#include <string.h>
#include "test_plugin_common.h"
static tam_result describe(const tam_host* h, tam_technique_desc* d) {
    const char* mode = getenv("TAMARIN_TEST_MISBEHAVE");
    (void)h;
    (void)d;
    if (mode && strcmp(mode, "abort") == 0) abort();
    if (mode && strcmp(mode, "exit") == 0) exit(0);
    {
        volatile int* null_pointer = 0;
        *null_pointer = 1;
    }
    return TAM_OK;
}
TEST_PLUGIN_TABLE("misbehaving", describe);
TAM_EXPORT const tam_plugin* tam_get_plugin(uint32_t v) { (void)v; return &k_plugin; }

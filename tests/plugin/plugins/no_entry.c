/* A shared library without tam_get_plugin. */
#include "test_plugin_common.h"
TAM_EXPORT int not_the_entry_point(void) { return 42; }

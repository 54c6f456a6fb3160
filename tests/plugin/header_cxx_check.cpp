// The plugin header compiles as C++ too (the C plugins compile it as C99 with -Wpedantic).
#include "tamarin/plugin.h"
#include "tamarin/plugin_helpers.h"  // the helpers compile as C++ too

#include <type_traits>

static_assert(std::is_standard_layout_v<tam_plugin>, "tam_plugin must be a plain C struct");
static_assert(std::is_trivially_copyable_v<tam_pass_desc>, "descriptors must be plain data");
static_assert(TAM_TEXTURE_2D == 0 && TAM_FILTER_DEFAULT == 0 && TAM_CLEAR_DEFAULT == 0,
              "zero must mean default");

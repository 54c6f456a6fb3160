tamarin_add_plugin(equirect_map SOURCES equirect_map.c)

tamarin_add_plugin(cube_map SOURCES cube_map.c)

tamarin_add_plugin(sphere_map SOURCES sphere_map.c)

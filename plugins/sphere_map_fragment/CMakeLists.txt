# The same source as sphere_map, built with the per-fragment shaders.
tamarin_add_plugin(sphere_map_fragment SOURCES ${PROJECT_SOURCE_DIR}/plugins/sphere_map/sphere_map.c)
target_compile_definitions(sphere_map_fragment PRIVATE TAM_SPHERE_MAP_PER_FRAGMENT)

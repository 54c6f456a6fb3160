tamarin_add_plugin(basic_texture SOURCES basic_texture.c)

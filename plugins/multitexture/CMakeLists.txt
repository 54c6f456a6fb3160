tamarin_add_plugin(multitexture SOURCES multitexture.c)

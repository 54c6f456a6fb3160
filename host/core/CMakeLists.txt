tamarin_add_module(core SOURCES diagnostic.cpp)

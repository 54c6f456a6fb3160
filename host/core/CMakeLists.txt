tamarin_add_module(core SOURCES diagnostic.cpp atomic_file.cpp file_access.cpp)

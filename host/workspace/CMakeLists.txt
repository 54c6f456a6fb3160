# The data model a workspace.toml becomes (workspace.h, pass_table.h); manifest/ reads and writes it.
tamarin_add_module(workspace
  SOURCES workspace.cpp conventional_names.cpp resource_table.cpp
  PUBLIC_LIBS tamarin::core glm::glm)

tamarin_add_module(workspace
  SOURCES workspace.cpp pass_table.cpp path_guard.cpp cube_face_names.cpp nearest_word.cpp manifest_limits.cpp manifest_edit.cpp
  PUBLIC_LIBS tamarin::core glm::glm
  PRIVATE_LIBS tomlplusplus::tomlplusplus)

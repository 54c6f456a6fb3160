tamarin_add_test(workspace_test
  SOURCES manifest_test.cpp pass_table_test.cpp path_guard_test.cpp nearest_word_test.cpp manifest_edit_test.cpp
          texture_sources_test.cpp mesh_data_manifest_test.cpp manifest_schema_test.cpp manifest_writer_test.cpp
          resolve_manifest_test.cpp write_workspace_test.cpp
  LIBS tamarin::manifest
  LABEL unit)

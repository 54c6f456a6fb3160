tamarin_add_test(reload_test
  SOURCES file_watcher_test.cpp editor_noise_test.cpp plugin_shadow_copy_test.cpp
  LIBS tamarin::reload ${CMAKE_DL_LIBS}
  LABEL unit)
# One shadow-copy test loads a copy of a real plugin.
add_dependencies(reload_test basic_texture)

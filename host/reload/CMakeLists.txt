# Hot reload without polling: inotify folder watches that report files whose bytes changed,
# and shadow copies of plugin libraries so dlopen never maps a file the linker is writing.
tamarin_add_module(reload
  SOURCES content_hash.cpp editor_noise.cpp file_watcher.cpp plugin_shadow_copy.cpp
          shadow_dir.cpp
  PUBLIC_LIBS tamarin::core)

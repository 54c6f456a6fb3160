tamarin_add_module(gl
  SOURCES shader_source.cpp info_log.cpp program_builder.cpp program_reflection.cpp gpu_timer.cpp object_census.cpp
  PUBLIC_LIBS tamarin::core PkgConfig::EPOXY)

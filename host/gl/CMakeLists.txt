tamarin_add_module(gl
  SOURCES info_log.cpp pass_state.cpp program_builder.cpp program_reflection.cpp gpu_timer.cpp object_census.cpp
          block_reflection.cpp
  PUBLIC_LIBS tamarin::plan tamarin::core PkgConfig::EPOXY)

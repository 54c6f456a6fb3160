tamarin_add_module(bench
  SOURCES reference_renderer.cpp bench_runner.cpp bench_report.cpp
  PUBLIC_LIBS tamarin::render tamarin::live tamarin::reference)

tamarin_add_test(reference_test
  SOURCES surface_intersection_test.cpp gl_sampling_test.cpp error_metrics_test.cpp
  LIBS tamarin::reference LABEL unit)

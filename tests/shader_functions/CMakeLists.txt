# Functions of the GLSL library (shaders/tamarin/) run on the GL device by a compute-shader
# harness and compared with double-precision references, hard cases included.
tamarin_add_test(shader_functions_test
  SOURCES glsl_harness.cpp harness_test.cpp sphere_map_test.cpp phong_test.cpp blinn_test.cpp
          normal_matrix_test.cpp srgb_test.cpp cube_map_sampling_test.cpp safe_normalize_test.cpp
  LIBS tamarin::gl tamarin::platform tamarin::image tamarin::scene LABEL gl)

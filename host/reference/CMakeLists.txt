# The double-precision reference: what a technique SHOULD render. Rays meet the built-in
# meshes' analytic surfaces, textures are sampled by GL's rules, and frames are compared with
# the result in linear colour. No GL: everything here runs on the CPU.
tamarin_add_module(reference
  SOURCES surface_intersection.cpp gl_sampling.cpp error_metrics.cpp
  PUBLIC_LIBS tamarin::scene tamarin::image)

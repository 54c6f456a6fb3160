tamarin_add_test(platform_gl_test SOURCES platform_gl_test.cpp
  LIBS tamarin::platform PkgConfig::EPOXY LABEL gl)

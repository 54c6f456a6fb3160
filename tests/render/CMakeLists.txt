tamarin_add_test(render_gl_test SOURCES render_gl_test.cpp
                 LIBS tamarin::render tamarin::platform LABEL gl)
add_dependencies(render_gl_test test_plugin_pulse basic_texture)

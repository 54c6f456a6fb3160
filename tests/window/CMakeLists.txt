# The window: its orbit camera (no GL), and `tamarin run` under the Xvfb that test.sh starts.
tamarin_add_test(orbit_camera_test SOURCES orbit_camera_test.cpp LIBS tamarin::live LABEL unit)
tamarin_add_test(window_model_test SOURCES window_model_test.cpp LIBS tamarin::window_model PkgConfig::EPOXY LABEL unit)
tamarin_add_test(window_test SOURCES window_test.cpp LIBS tamarin::image LABEL gl)
target_compile_definitions(window_test PRIVATE TAMARIN_EXECUTABLE="$<TARGET_FILE:tamarin>"
  TAMARIN_WATCH_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins/watch")
add_dependencies(window_test tamarin basic_texture test_plugin_solid)
tamarin_add_test(window_panel_test SOURCES window_panel_test.cpp LIBS tamarin::image LABEL gl)
target_compile_definitions(window_panel_test PRIVATE TAMARIN_EXECUTABLE="$<TARGET_FILE:tamarin>"
  TAMARIN_WATCH_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins/watch")
add_dependencies(window_panel_test tamarin basic_texture test_plugin_solid)

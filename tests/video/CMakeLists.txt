# Frames out (host/video/): which frames and times, the stream's layouts (unit), and replay's
# videos and stdout streams end to end, decoded again through the same FFmpeg module (gl).
tamarin_add_test(frame_output_test SOURCES frame_output_test.cpp LIBS tamarin::video LABEL unit)
tamarin_add_test(video_replay_test SOURCES video_replay_test.cpp LIBS tamarin::video LABEL gl)
target_compile_definitions(video_replay_test PRIVATE TAMARIN_EXECUTABLE="$<TARGET_FILE:tamarin>"
  TAMARIN_TEST_SHADER_DIR="${PROJECT_SOURCE_DIR}/tests/data/shaders")
add_dependencies(video_replay_test tamarin basic_texture tamarin_video_ffmpeg test_plugin_misbehaving)

# The window's recording (key V, the record button) under a private Xvfb, as tests/window/ drives
# `tamarin run`.
find_package(X11 REQUIRED)
tamarin_add_test(window_recording_test SOURCES window_recording_test.cpp ../window/window_capture.cpp
  LIBS tamarin::video X11::X11 LABEL gl)
target_compile_definitions(window_recording_test PRIVATE TAMARIN_EXECUTABLE="$<TARGET_FILE:tamarin>"
  TAMARIN_WATCH_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins/watch")
add_dependencies(window_recording_test tamarin basic_texture tamarin_video_ffmpeg)

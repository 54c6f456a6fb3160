# video/: frames out of replay and the window (frame_sink.h): numbered images, video files,
# streams on stdout. Only video/ uses FFmpeg, and only in the MODULE below, loaded on first use.
include(GNUInstallDirs)
tamarin_add_module(video
  SOURCES frame_output.cpp frame_sink.cpp frame_stream.cpp video_module.cpp video_recorder.cpp
  PUBLIC_LIBS tamarin::image tamarin::core
  PRIVATE_LIBS Threads::Threads)
target_compile_definitions(tamarin_video PRIVATE
  TAMARIN_VIDEO_MODULE_BUILD_DIR="${CMAKE_BINARY_DIR}"
  TAMARIN_VIDEO_MODULE_INSTALL_DIR="${CMAKE_INSTALL_LIBDIR}/tamarin")

# tamarin_video_ffmpeg.so: encoding and decoding through libavformat, libavcodec, libswscale
# and libavutil (video_module.h). Beside the executable in the build tree; installed to
# lib/tamarin/. Only its entry point is exported.
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
add_library(tamarin_video_ffmpeg MODULE video_entry.cpp ffmpeg_encoder.cpp ffmpeg_decoder.cpp
  ${PROJECT_SOURCE_DIR}/host/image/image.cpp)
target_compile_features(tamarin_video_ffmpeg PRIVATE cxx_std_20)
target_include_directories(tamarin_video_ffmpeg PRIVATE ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(tamarin_video_ffmpeg PRIVATE tamarin::core glm::glm PkgConfig::FFMPEG)
# --no-undefined: a symbol the host has but the module lacks fails the link, not the dlopen.
target_link_options(tamarin_video_ffmpeg PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
set_target_properties(tamarin_video_ffmpeg PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
tamarin_set_warnings(tamarin_video_ffmpeg)
if(NOT TAMARIN_FUZZ)
  add_dependencies(tamarin_video tamarin_video_ffmpeg)
endif()
install(TARGETS tamarin_video_ffmpeg LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/tamarin)

# tamarin_add_plugin(NAME SOURCES file.c… [SHADERS DIR] [OUTPUT_DIR DIR])
#
# A Tamarin technique plugin: a MODULE library named NAME.so (no "lib" prefix: the host finds
# plugins by name) with hidden visibility, so tam_get_plugin is its only export. It lands in
# OUTPUT_DIR (default: the current binary folder), which is what `tamarin --plugin-path` takes.
#
# SHADERS DIR: the plugin's shaders, linked as `shaders/` beside the library (copied where the
# file system has no symbolic links). The host searches a plugin's folder and its shaders/ first
# for the shader paths the plugin declares, and `tamarin watch` sees saves through the link, so
# editing the sources is live; one SHADERS folder per OUTPUT_DIR.
function(tamarin_add_plugin name)
  cmake_parse_arguments(P "" "OUTPUT_DIR;SHADERS" "SOURCES" ${ARGN})
  if(NOT P_SOURCES)
    message(FATAL_ERROR "tamarin_add_plugin(${name}): SOURCES is required")
  endif()
  if(NOT P_OUTPUT_DIR)
    set(P_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
  endif()
  add_library(${name} MODULE ${P_SOURCES})
  target_link_libraries(${name} PRIVATE tamarin::plugin_api)
  set_target_properties(${name} PROPERTIES PREFIX "" SUFFIX ".so" C_STANDARD 99 C_STANDARD_REQUIRED ON
    C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden LIBRARY_OUTPUT_DIRECTORY ${P_OUTPUT_DIR})
  if(P_SHADERS)
    get_filename_component(shaders ${P_SHADERS} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    if(NOT IS_DIRECTORY ${shaders})
      message(FATAL_ERROR "tamarin_add_plugin(${name}): SHADERS ${P_SHADERS} is not a folder")
    endif()
    file(MAKE_DIRECTORY ${P_OUTPUT_DIR})
    if(NOT EXISTS ${P_OUTPUT_DIR}/shaders)
      file(CREATE_LINK ${shaders} ${P_OUTPUT_DIR}/shaders COPY_ON_ERROR SYMBOLIC)
    endif()
  endif()
endfunction()

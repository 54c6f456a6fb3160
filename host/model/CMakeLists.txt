# Models from files: a scene Mesh (no GL). Assimp is only in the MODULE below, loaded on the
# first import (model_module.h); the executable links the forwarder.
include(GNUInstallDirs)
tamarin_add_module(model SOURCES model_module.cpp tangent_frames.cpp
  PUBLIC_LIBS tamarin::scene tamarin::manifest tamarin::core glm::glm)
target_compile_definitions(tamarin_model PRIVATE
  TAMARIN_MODEL_MODULE_BUILD_DIR="${CMAKE_BINARY_DIR}"
  TAMARIN_MODEL_MODULE_INSTALL_DIR="${CMAKE_INSTALL_LIBDIR}/tamarin")

# tamarin_model_assimp.so: beside the executable in the build tree; installed to lib/tamarin/.
# Only its entry point is exported, and the static libraries inside it stay hidden.
add_library(tamarin_model_assimp MODULE model_entry.cpp model_import.cpp tangent_frames.cpp)
target_compile_features(tamarin_model_assimp PRIVATE cxx_std_20)
target_include_directories(tamarin_model_assimp PRIVATE ${PROJECT_SOURCE_DIR}/host ${PROJECT_SOURCE_DIR}/host/include)
target_link_libraries(tamarin_model_assimp PRIVATE tamarin::scene tamarin::manifest tamarin::core glm::glm assimp::assimp)
target_link_options(tamarin_model_assimp PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(tamarin_model_assimp PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
tamarin_set_warnings(tamarin_model_assimp)
add_dependencies(tamarin_model tamarin_model_assimp)
install(TARGETS tamarin_model_assimp LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/tamarin)

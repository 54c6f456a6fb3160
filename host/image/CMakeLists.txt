# Debian 12's OpenImageIO config lists /usr/include/opencv4 among its include directories even
# when OpenCV is not installed, and CMake refuses imported targets with missing paths. Drop the
# paths that do not exist (the target is shared, so this also fixes the tests that link it).
foreach(property INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(dirs OpenImageIO::OpenImageIO ${property})
  if(dirs)
    set(existing "")
    foreach(dir IN LISTS dirs)
      if(EXISTS "${dir}")
        list(APPEND existing "${dir}")
      endif()
    endforeach()
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${property} "${existing}")
  endif()
endforeach()

include(GNUInstallDirs)

# image/ without OpenImageIO: PNG and JPEG read through libpng and libjpeg, PNG written with
# libdeflate, compare, generators,
# the frame writer. What needs OpenImageIO is the MODULE below, loaded on first use.
tamarin_add_module(image
  SOURCES image.cpp image_io.cpp png_codec.cpp fast_deflate.cpp jpeg_codec.cpp atomic_write.cpp frame_writer.cpp
          image_compare.cpp image_generators.cpp cube_map.cpp oiio_module.cpp flip.cpp dds_file.cpp
  PUBLIC_LIBS tamarin::core glm::glm
  PRIVATE_LIBS PNG::PNG PkgConfig::LIBDEFLATE JPEG::JPEG Threads::Threads)
target_compile_definitions(tamarin_image PRIVATE
  TAMARIN_IMAGE_MODULE_BUILD_DIR="${CMAKE_BINARY_DIR}"
  TAMARIN_IMAGE_MODULE_INSTALL_DIR="${CMAKE_INSTALL_LIBDIR}/tamarin")

# tamarin_image_oiio.so: EXR/HDR/TIFF/TGA … input, EXR output, contact sheets (oiio_module.h).
# Beside the executable in the build tree; installed to lib/tamarin/. Only its entry point is
# exported, and the static libraries inside it stay hidden.
add_library(tamarin_image_oiio MODULE oiio_entry.cpp oiio_image_io.cpp contact_sheet.cpp image.cpp)
target_compile_features(tamarin_image_oiio PRIVATE cxx_std_20)
target_include_directories(tamarin_image_oiio PRIVATE ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(tamarin_image_oiio PRIVATE tamarin::core glm::glm OpenImageIO::OpenImageIO)
target_link_options(tamarin_image_oiio PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(tamarin_image_oiio PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
tamarin_set_warnings(tamarin_image_oiio)
# Not in the fuzz build: fuzz_image exercises the PNG/JPEG entry and the format sniffing, and
# an unknown format there ends at "cannot find tamarin_image_oiio.so", never in OpenImageIO.
if(NOT TAMARIN_FUZZ)
  add_dependencies(tamarin_image tamarin_image_oiio)
endif()
install(TARGETS tamarin_image_oiio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/tamarin)

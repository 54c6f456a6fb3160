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

tamarin_add_module(image
  SOURCES image.cpp image_io.cpp png_codec.cpp atomic_write.cpp frame_writer.cpp image_compare.cpp image_generators.cpp cube_map.cpp contact_sheet.cpp
  PUBLIC_LIBS tamarin::core glm::glm
  PRIVATE_LIBS OpenImageIO::OpenImageIO PNG::PNG Threads::Threads)

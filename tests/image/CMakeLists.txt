# The tests write JPEG, HDR and 16-bit PNG fixtures with OpenImageIO directly, since the module
# itself only writes PNG and EXR; they link it explicitly for that. The PNG encoder's output is
# decoded with libpng and inflated with libdeflate directly, so they are linked too.
tamarin_add_test(image_test
  SOURCES image_basics_test.cpp image_generators_test.cpp image_io_test.cpp
          image_compare_test.cpp cube_map_test.cpp contact_sheet_test.cpp frame_writer_test.cpp png_encoder_test.cpp dds_file_test.cpp
  LIBS tamarin::image OpenImageIO::OpenImageIO PNG::PNG PkgConfig::LIBDEFLATE
  LABEL unit)

tamarin_add_test(model_test SOURCES model_import_test.cpp tangent_frames_test.cpp
  LIBS tamarin::model LABEL unit)

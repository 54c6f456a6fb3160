tamarin_add_test(core_test
  SOURCES paths_test.cpp message_text_test.cpp diagnostic_format_test.cpp
  LIBS tamarin::core
  LABEL unit)

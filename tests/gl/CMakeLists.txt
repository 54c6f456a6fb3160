# host/gl/ without a GL context: the driver-log parser.
tamarin_add_test(info_log_test SOURCES info_log_test.cpp LIBS tamarin::gl LABEL unit)

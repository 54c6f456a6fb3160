tamarin_add_test(seed_verbatim_test SOURCES seed_verbatim_test.cpp LIBS tamarin::core LABEL unit)

# The bench's quick mode as a functional test: it must produce the whole report with sane
# figures. Its timings are printed, never asserted. One CTest test (no per-case discovery):
# the cases share one bench run.
add_executable(bench_quick_test bench_quick_test.cpp)
target_link_libraries(bench_quick_test PRIVATE GTest::gtest_main)
target_include_directories(bench_quick_test PRIVATE ${TAMARIN_TEST_COMMON_DIR})
target_compile_features(bench_quick_test PRIVATE cxx_std_20)
target_compile_definitions(bench_quick_test PRIVATE TAMARIN_EXECUTABLE="$<TARGET_FILE:tamarin>"
  TAMARIN_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins"
  TAMARIN_TEST_SHADER_DIR="${PROJECT_SOURCE_DIR}/tests/data/shaders")
tamarin_set_warnings(bench_quick_test)
add_dependencies(bench_quick_test tamarin tamarin_plugins test_plugin_misbehaving)
add_test(NAME BenchQuick.Report COMMAND bench_quick_test)
set_tests_properties(BenchQuick.Report PROPERTIES LABELS gl TIMEOUT 300)

tamarin_add_test(pareto_front_test SOURCES pareto_front_test.cpp LIBS tamarin::bench LABEL unit)

# Tests by CTest label: unit (no GL), gl (headless EGL context), golden (image compares).
# bench is never part of the default run.

# Headers every suite may include (tests/common has no CMakeLists.txt, so the glob skips it).
# Captured here: inside the function CMAKE_CURRENT_SOURCE_DIR is the calling subdirectory.
set(TAMARIN_TEST_COMMON_DIR ${CMAKE_CURRENT_SOURCE_DIR}/common)

# tamarin_add_test(NAME SOURCES ... LIBS ... LABEL unit|gl|golden)
function(tamarin_add_test name)
  cmake_parse_arguments(T "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${TAMARIN_TEST_COMMON_DIR})
  target_compile_definitions(${name} PRIVATE
    TAMARIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TAMARIN_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins"
    TAMARIN_PLUGIN_DIR="${TAMARIN_PLUGIN_DIR}")
  tamarin_set_warnings(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS ${T_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS test_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

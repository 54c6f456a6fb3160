# Label fuzz: libFuzzer over the manifest reader, the shader preprocessor, the driver-log
# parser and the image loaders' entry (tests/fuzz/targets). One test builds the targets with
# clang in build/fuzz (a build of its own: libFuzzer and the sanitizers need clang, the project
# builds with g++); then one test per target fuzzes it for TAMARIN_FUZZ_SECONDS (25) from its
# seed corpus in tests/fuzz/corpus/. Without clang++-14 the label has no tests, and says so.
find_program(TAMARIN_CLANGXX clang++-14)
if(NOT TAMARIN_CLANGXX)
  message(STATUS "clang++-14 not found: no fuzz tests (Debian packages clang-14 libclang-rt-14-dev)")
  return()
endif()

set(fuzz_script ${CMAKE_CURRENT_SOURCE_DIR}/fuzz.sh)
set(fuzz_build ${CMAKE_BINARY_DIR}/fuzz)
add_test(NAME fuzz_build COMMAND ${fuzz_script} build ${PROJECT_SOURCE_DIR} ${fuzz_build})
set_tests_properties(fuzz_build PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_targets TIMEOUT 900)
foreach(target fuzz_manifest fuzz_preprocessor fuzz_info_log fuzz_image)
  add_test(NAME ${target} COMMAND ${fuzz_script} run ${PROJECT_SOURCE_DIR} ${fuzz_build} ${target})
  # The budget is fuzzing time; the timeout only catches a run that never ends.
  set_tests_properties(${target} PROPERTIES LABELS fuzz FIXTURES_REQUIRED fuzz_targets TIMEOUT 300)
endforeach()

# libFuzzer targets, one per entry that reads what a user (or a driver) hands the host. Built
# only in a TAMARIN_FUZZ build (clang, ASan, UBSan); tests/fuzz/fuzz.sh configures, builds and
# runs them, and tests/fuzz/CMakeLists.txt makes each run a CTest test labelled fuzz.
function(tamarin_add_fuzz_target name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  tamarin_set_warnings(${name})
endfunction()

tamarin_add_fuzz_target(fuzz_manifest LIBS tamarin::workspace)
tamarin_add_fuzz_target(fuzz_preprocessor LIBS tamarin::plan)
tamarin_add_fuzz_target(fuzz_info_log LIBS tamarin::gl)
tamarin_add_fuzz_target(fuzz_image LIBS tamarin::image)
add_custom_target(tamarin_fuzz_targets)
add_dependencies(tamarin_fuzz_targets fuzz_manifest fuzz_preprocessor fuzz_info_log fuzz_image)

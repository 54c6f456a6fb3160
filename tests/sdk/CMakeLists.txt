# The installed SDK end to end (install, scaffold, build out of tree two ways, replay, watch a
# rebuild): one script, because what it checks is the user's shell session.
add_test(NAME Sdk.EndToEnd COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sdk_end_to_end.sh ${CMAKE_BINARY_DIR})
set_tests_properties(Sdk.EndToEnd PROPERTIES LABELS gl TIMEOUT 300)

tamarin_add_test(sdk_cli_test SOURCES sdk_cli_test.cpp LABEL unit)
target_include_directories(sdk_cli_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/replay)
target_compile_definitions(sdk_cli_test PRIVATE TAMARIN_EXECUTABLE="$<TARGET_FILE:tamarin>")
add_dependencies(sdk_cli_test tamarin basic_texture dynamic_cube_map)

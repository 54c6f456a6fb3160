add_executable(tamarin main.cpp session.cpp replay_command.cpp run_command.cpp)
target_link_libraries(tamarin PRIVATE tamarin::render tamarin::platform CLI11::CLI11)
tamarin_set_warnings(tamarin)
set_target_properties(tamarin PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

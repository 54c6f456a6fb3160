# Benchmarks: label bench, never in the default run (test.sh passes -LE bench).
add_executable(reload_latency_bench reload_latency_bench.cpp)
target_link_libraries(reload_latency_bench PRIVATE tamarin::live)
target_compile_definitions(reload_latency_bench PRIVATE TAMARIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
tamarin_set_warnings(reload_latency_bench)
add_dependencies(reload_latency_bench basic_texture multitexture sphere_map sphere_map_fragment
                 sphere_map_phong cube_map cube_map_phong dynamic_cube_map)
add_test(NAME reload_latency_bench COMMAND reload_latency_bench)
set_tests_properties(reload_latency_bench PROPERTIES LABELS bench TIMEOUT 3600)

# Replay at scale: shards and their partition, report merge, expectations and flakes, FLIP,
# goldens per device (unit and gl), and a real single-node Slurm running a job array (slurm).
tamarin_add_plugin(test_plugin_flaky SOURCES plugins/flaky.c OUTPUT_DIR ${CMAKE_BINARY_DIR}/test_plugins)
set_target_properties(test_plugin_flaky PROPERTIES OUTPUT_NAME flaky)

tamarin_add_test(scale_unit_test SOURCES shard_plan_test.cpp expectations_test.cpp report_json_test.cpp flip_test.cpp
                 device_key_test.cpp LIBS tamarin::scale tamarin::manifest tamarin::image tamarin::platform LABEL unit)

tamarin_add_test(scale_replay_test SOURCES scale_replay_test.cpp LIBS tamarin::scale tamarin::image LABEL gl)
target_include_directories(scale_replay_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/replay)
target_compile_definitions(scale_replay_test PRIVATE TAMARIN_EXECUTABLE="$<TARGET_FILE:tamarin>")
add_dependencies(scale_replay_test tamarin basic_texture test_plugin_flaky)

# Starts munged, slurmctld and slurmd (Debian's munge and slurm-wlm) in a scratch folder, runs
# docs/slurm/replay-array.sbatch over 4 shards and the dependent merge job, and compares the
# merged report and images with one process's. Needs root (the daemons run as root).
add_test(NAME slurm_job_array
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_job_array_test.sh $<TARGET_FILE:tamarin> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_job_array PROPERTIES LABELS slurm TIMEOUT 600 SKIP_RETURN_CODE 77)

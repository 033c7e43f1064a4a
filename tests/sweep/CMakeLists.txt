# Sweep tests: the engine's pieces (axes, sweep files, run ids, claims, CSV cells, the job script), the
# command through the real binary, and a private Slurm cluster running the generated job script.
add_executable(sweep_test axes_test.cpp sweep_file_test.cpp claims_test.cpp results_test.cpp past_obstacles_test.cpp
               contenders_test.cpp)
target_link_libraries(sweep_test PRIVATE polywall_sweep polywall_test_common fmt::fmt GTest::gtest_main
                      polywall_warnings)
target_compile_definitions(sweep_test PRIVATE POLYWALL_SWEEP_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(sweep_test PROPERTIES LABELS sweep)

# A sweep's potential run and the whole scenario's on the paper's three obstacles clear at the same step
# (docs/model.md, "Past the obstacles"): two paper-scale runs, slow.
add_executable(sweep_past_paper_test past_paper_test.cpp)
target_link_libraries(sweep_past_paper_test PRIVATE polywall_sweep polywall_test_common fmt::fmt GTest::gtest_main
                      polywall_warnings)
target_compile_definitions(sweep_past_paper_test PRIVATE POLYWALL_SWEEP_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
                           POLYWALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME sweep.past_paper COMMAND sweep_past_paper_test)
set_tests_properties(sweep.past_paper PROPERTIES LABELS "sweep;slow")

add_executable(sweep_command_test sweep_command_test.cpp)
target_link_libraries(sweep_command_test PRIVATE polywall_test_common nlohmann_json::nlohmann_json fmt::fmt
                      GTest::gtest_main polywall_warnings)
target_include_directories(sweep_command_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(sweep_command_test PRIVATE POLYWALL_SWEEP_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(sweep_command_test polywall)
gtest_discover_tests(sweep_command_test PROPERTIES LABELS "sweep")

# Sweeps over a scenario's contenders: each point equals, to the byte, `polywall run` of that contender.
add_executable(sweep_contenders_command_test contenders_command_test.cpp)
target_link_libraries(sweep_contenders_command_test PRIVATE polywall_test_common nlohmann_json::nlohmann_json
                      fmt::fmt GTest::gtest_main polywall_warnings)
target_include_directories(sweep_contenders_command_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(sweep_contenders_command_test PRIVATE POLYWALL_SWEEP_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(sweep_contenders_command_test polywall)
gtest_discover_tests(sweep_contenders_command_test PROPERTIES LABELS "sweep")

# A private single-node Slurm (munged, slurmctld, slurmd from Debian) runs the generated sweep.sbatch: 12
# runs in 6 shards, two arrays (MaxArraySize=4) and the merge job; its results.csv must equal a local run's;
# then a failing shard, which the merge job must name. Never skipped: daemons
# that cannot start fail it with their logs.
add_test(NAME sweep.slurm_cluster
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/slurm_cluster_test.py $<TARGET_FILE:polywall>
                 ${CMAKE_CURRENT_SOURCE_DIR}/tiny-sweep.json)
set_tests_properties(sweep.slurm_cluster PROPERTIES LABELS "sweep;slurm" TIMEOUT 400)

# A million-run plan with --slurm 1000 under an address-space limit of 1 GB (tens of seconds: slow).
add_executable(sweep_scale_test sweep_scale_test.cpp)
target_link_libraries(sweep_scale_test PRIVATE polywall_test_common fmt::fmt GTest::gtest_main polywall_warnings)
target_include_directories(sweep_scale_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(sweep_scale_test PRIVATE POLYWALL_SWEEP_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(sweep_scale_test polywall)
add_test(NAME sweep.plan_million COMMAND sweep_scale_test)
set_tests_properties(sweep.plan_million PROPERTIES LABELS "sweep;slow" TIMEOUT 900)

# --merge of 100,000 synthetic run results against a merge written independently in Python.
add_test(NAME sweep.merge_scale
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/merge_scale_test.py $<TARGET_FILE:polywall>
                 ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(sweep.merge_scale PROPERTIES LABELS "sweep;slow" TIMEOUT 900)

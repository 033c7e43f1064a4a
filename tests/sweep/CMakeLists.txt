# Sweep tests: the engine's pieces (axes, sweep files, run ids, claims, CSV cells, the job script), the
# command through the real binary, and a private Slurm cluster running the generated job script.
add_executable(sweep_test axes_test.cpp sweep_file_test.cpp claims_test.cpp results_test.cpp)
target_link_libraries(sweep_test PRIVATE polywall_sweep fmt::fmt GTest::gtest_main polywall_warnings)
target_compile_definitions(sweep_test PRIVATE POLYWALL_SWEEP_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(sweep_test PROPERTIES LABELS sweep)

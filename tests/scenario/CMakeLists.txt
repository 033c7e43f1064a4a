# The scenario boundary's tests: parsing and validation with JSON paths, names, sweep paths, obstacle
# transforms, the lattice's start and the obstacles' signed distances. They link the boundary alone.
add_executable(scenario_test
  geometry_test.cpp
  scenario_test.cpp
  names_test.cpp
  formation_test.cpp
  scenario_paths_test.cpp
  obstacle_transform_test.cpp
  mps_scenario_test.cpp
  contenders_test.cpp
  orca_scenario_test.cpp
  clear_margin_test.cpp
  stage_reader_test.cpp
)
target_link_libraries(scenario_test PRIVATE polywall_scenario polywall_test_common nlohmann_json::nlohmann_json
                      fmt::fmt GTest::gtest_main polywall_warnings)
target_compile_definitions(scenario_test PRIVATE POLYWALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(scenario_test PROPERTIES LABELS scenario)

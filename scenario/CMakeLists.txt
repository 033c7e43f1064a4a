# The scenario boundary (docs/layout.md): JSON in, a validated Scenario out, every error with its JSON path.
# It includes nothing of sim/: what validation needs of the model's world (signed distances to obstacles,
# the lattice's start, the navigation field's grid box) lives here, and sim/ uses it from here.
add_library(polywall_scenario
  error.cpp
  text.cpp
  names.cpp
  scenario.cpp
  scenario_parse.cpp
  contenders.cpp
  scenario_safety.cpp
  stage_reader.cpp
  scenario_paths.cpp
  json_text.cpp
  obstacle_transform.cpp
  scenario_json.cpp
  field_generator.cpp
  field_box.cpp
  geometry.cpp
  formation.cpp
)
target_include_directories(polywall_scenario PUBLIC ${PROJECT_SOURCE_DIR})
# scenario/scenario_paths.h takes and returns nlohmann::json: its users need the header too.
target_link_libraries(polywall_scenario PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE fmt::fmt
                      polywall_warnings)
# The same floating-point rules as sim/ (sim/CMakeLists.txt): the signed distances computed here are the
# model's, and must round alike in validation and in the step.
target_compile_options(polywall_scenario PRIVATE -ffp-contract=off -fno-trapping-math -fno-math-errno)

add_library(polywall_sim
  text.cpp
  scenario.cpp
  scenario_parse.cpp
  geometry.cpp
  formation.cpp
  neighbour_grid.cpp
  forces.cpp
  metrics.cpp
  simulation.cpp
)
target_include_directories(polywall_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(polywall_sim PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json fmt::fmt
                      Threads::Threads polywall_warnings)

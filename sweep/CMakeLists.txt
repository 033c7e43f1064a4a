# polywall_sweep: many runs from one sweep file, on one machine or as Slurm shards (above sim, below
# report and app). The Python module and the command line both drive it through sweep/sweep.h.
add_library(polywall_sweep
  axes.cpp
  sweep_file.cpp
  study_contenders.cpp
  plan.cpp
  plan_json.cpp
  claims.cpp
  results.cpp
  run_one.cpp
  runner.cpp
  slurm.cpp
)
target_include_directories(polywall_sweep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(polywall_sweep PUBLIC polywall_sim nlohmann_json::nlohmann_json
                      PRIVATE polywall_store fmt::fmt Threads::Threads polywall_warnings)

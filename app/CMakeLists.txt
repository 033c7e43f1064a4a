add_executable(polywall
  main.cpp
  cli.cpp
  progress.cpp
  run_files.cpp
  output_folder.cpp
  run_plan.cpp
  run_command.cpp
  validate_command.cpp
  render_command.cpp
  report_command.cpp
  diff_command.cpp
  sweep_command.cpp
)
target_link_libraries(polywall PRIVATE polywall_sweep polywall_report polywall_render polywall_sim nlohmann_json::nlohmann_json
                      fmt::fmt Threads::Threads polywall_warnings)
# The binary's location, for tests that run it as a user would.
set(POLYWALL_EXE $<TARGET_FILE:polywall> CACHE INTERNAL "")

# Two binaries, one command line (app/draw_binary.h). polywall runs the commands that need no renderer
# (run, validate, generate) and links neither Mesa nor Cairo, so a run starts in a few milliseconds instead
# of paying for LLVM's relocations; it hands render, report, diff and sweep to polywall-draw, which has
# every command.
add_library(polywall_app_common OBJECT
  cli.cpp
  progress.cpp
  run_plan.cpp
  run_command.cpp
  validate_command.cpp
  generate_command.cpp
  draw_binary.cpp
)
target_link_libraries(polywall_app_common PRIVATE polywall_store polywall_sim nlohmann_json::nlohmann_json
                      fmt::fmt polywall_warnings)

add_executable(polywall_draw
  main.cpp
  render_command.cpp
  report_command.cpp
  diff_command.cpp
  sweep_command.cpp
)
set_target_properties(polywall_draw PROPERTIES OUTPUT_NAME polywall-draw)
target_compile_definitions(polywall_draw PRIVATE POLYWALL_DRAW)
target_link_libraries(polywall_draw PRIVATE polywall_app_common polywall_sweep polywall_report polywall_render
                      polywall_store polywall_sim nlohmann_json::nlohmann_json fmt::fmt Threads::Threads
                      polywall_warnings)

add_executable(polywall main.cpp)
target_link_libraries(polywall PRIVATE polywall_app_common polywall_store polywall_sim
                      nlohmann_json::nlohmann_json fmt::fmt Threads::Threads polywall_warnings)
# Whatever runs polywall may hand a command to polywall-draw: building one builds both.
add_dependencies(polywall polywall_draw)
# The binary's location, for tests that run it as a user would.
set(POLYWALL_EXE $<TARGET_FILE:polywall> CACHE INTERNAL "")
